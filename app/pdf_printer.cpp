// report --pdf through Chromium: a temporary folder holds the page, the profile and the
// PDF; Chromium's own chatter goes to a log there, quoted in the error when it fails.
#include "pdf_printer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

#include "commands.h"

namespace gaitscope::app {
namespace {

namespace fs = std::filesystem;

extern "C" char** environ;

constexpr auto kPrintTimeout = std::chrono::seconds(120);

bool isExecutable(const fs::path& path) {
  return !path.empty() && fs::is_regular_file(path) && ::access(path.c_str(), X_OK) == 0;
}

/// A new, empty folder under the system's temporary folder; removed by the destructor.
struct TemporaryFolder {
  fs::path path;
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "gaitscope-pdf-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw RuntimeFailure("--pdf: cannot create a temporary folder in " +
                           fs::temp_directory_path().string());
    path = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// Runs argv with stdout and stderr to `log`; the exit status, or -1 when it ran too long
/// (it is then killed).
int runLogged(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const std::string& arg : argv)
    args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return 127;
  const auto deadline = std::chrono::steady_clock::now() + kPrintTimeout;
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid)
      return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

} // namespace

fs::path findChromium() {
  if (const char* chosen = std::getenv("GAITSCOPE_CHROMIUM"))
    return isExecutable(chosen) ? fs::path(chosen) : fs::path();
  const char* path = std::getenv("PATH");
  std::istringstream folders(path ? path : "/usr/bin:/bin");
  for (std::string folder; std::getline(folders, folder, ':');)
    if (!folder.empty() && isExecutable(fs::path(folder) / "chromium"))
      return fs::path(folder) / "chromium";
  return {};
}

void requireChromium() {
  if (findChromium().empty())
    throw RuntimeFailure(
        "--pdf needs Debian's headless Chromium, which was not found (`chromium` on PATH, or "
        "$GAITSCOPE_CHROMIUM); install it with scripts/setup (apt-get install chromium), or "
        "print the HTML page from a browser");
}

std::string printPdf(const std::string& html) {
  requireChromium();
  const fs::path chromium = findChromium();
  TemporaryFolder folder;
  const fs::path page = folder.path / "report.html", pdf = folder.path / "report.pdf",
                 log = folder.path / "chromium.log";
  std::ofstream(page, std::ios::binary) << html;
  const std::vector<std::string> argv = {chromium.string(),
                                         "--headless",
                                         "--no-sandbox",
                                         "--disable-gpu",
                                         "--no-first-run",
                                         "--disable-background-networking",
                                         "--disable-component-update",
                                         "--disable-sync",
                                         "--user-data-dir=" + (folder.path / "profile").string(),
                                         "--print-to-pdf=" + pdf.string(),
                                         "--no-pdf-header-footer",
                                         "file://" + page.string()};
  const int status = runLogged(argv, log);
  std::string bytes = fs::exists(pdf) ? readFile(pdf) : std::string();
  if (status != 0 || bytes.rfind("%PDF", 0) != 0) {
    std::string tail = readFile(log);
    if (tail.size() > 400)
      tail = "..." + tail.substr(tail.size() - 400);
    throw RuntimeFailure("--pdf: " + chromium.string() +
                         (status == -1 ? std::string(" did not finish within 120 s")
                                       : " exited with status " + std::to_string(status)) +
                         (bytes.empty() ? " and wrote no PDF" : "") +
                         (tail.empty() ? "" : "; its output: " + tail));
  }
  return bytes;
}

} // namespace gaitscope::app
