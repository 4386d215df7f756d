// `gaitscope simulate [CONFIG] [--set key=value]... --csv FILE`: the per-frame CSV.
// The CSV is written to a temporary file beside FILE and renamed at the end, so a failed
// run never creates or truncates FILE.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <vector>

#include "commands.h"
#include "gaitscope/csv.h"
#include "gaitscope/walk.h"

namespace gaitscope::app {
namespace {

namespace fs = std::filesystem;

std::string inQuotes(const std::string& text) {
  return "\"" + text + "\"";
}

/// A temporary file beside the target, removed unless commit() renamed it onto the target.
class ReplacingFile {
public:
  explicit ReplacingFile(const std::string& target) : target_(target) {
    const fs::path targetPath(target);
    std::error_code error;
    if (target.empty())
      throw UsageError("--csv: the file name is empty; use --csv FILE or --csv -");
    if (fs::is_directory(targetPath, error))
      throw UsageError("--csv " + inQuotes(target) + ": is a directory, expected a file name");
    const fs::path directory =
        targetPath.has_parent_path() ? targetPath.parent_path() : fs::path(".");
    if (!fs::is_directory(directory, error)) // like render and export: a usage error, exit 2
      throw UsageError("--csv " + inQuotes(target) +
                       ": cannot write: " + inQuotes(directory.string()) +
                       (fs::exists(directory, error) ? " is not a directory" : " does not exist"));

    std::string pattern =
        (directory / ("." + targetPath.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
      throw RuntimeFailure("--csv " + inQuotes(target) + ": cannot write in " +
                           inQuotes(directory.string()) + ": " + std::strerror(errno));
    temporary_ = name.data();
    // mkstemp makes the file 0600; give it the mode a plain create (or the old file) would have.
    struct stat existing {};
    mode_t mode = 0;
    if (::stat(target.c_str(), &existing) == 0) {
      mode = existing.st_mode & 07777;
    } else {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      mode = 0666 & ~mask;
    }
    ::fchmod(fd, mode);
    ::close(fd);
    stream_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!stream_)
      fail("cannot open the temporary file " + inQuotes(temporary_));
  }
  ReplacingFile(const ReplacingFile&) = delete;
  ReplacingFile& operator=(const ReplacingFile&) = delete;
  ~ReplacingFile() {
    if (!committed_) {
      stream_.close();
      std::remove(temporary_.c_str());
    }
  }

  std::ostream& stream() { return stream_; }

  /// Flushes, checks for write errors and moves the file onto the target.
  void commit() {
    stream_.flush();
    if (!stream_)
      fail("write error (disk full?)");
    stream_.close();
    if (stream_.fail())
      fail("write error while closing");
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0)
      fail(std::string("cannot rename the temporary file onto it: ") + std::strerror(errno));
    committed_ = true;
  }

private:
  [[noreturn]] void fail(const std::string& what) {
    throw RuntimeFailure("--csv " + inQuotes(target_) + ": " + what);
  }

  std::string target_;
  std::string temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

RuntimeFailure reachLost(const ReachLostError& e) {
  return RuntimeFailure(std::string("the walk stopped: ") + e.what() +
                        "; no CSV was written. Try a shorter step_length, or run "
                        "'gaitscope check' with the same configuration");
}

void writeToStdout(const GaitModel& model) {
  // Buffer in an anonymous temporary file (flat memory for long walks), so a run that loses
  // reach prints no partial CSV.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> buffer(std::tmpfile(), &std::fclose);
  if (!buffer)
    throw RuntimeFailure(std::string("--csv -: cannot create a temporary file: ") +
                         std::strerror(errno));
  const auto put = [&](const std::string& line) {
    if (std::fputs(line.c_str(), buffer.get()) < 0 || std::fputc('\n', buffer.get()) < 0)
      throw RuntimeFailure(std::string("--csv -: cannot write the temporary file: ") +
                           std::strerror(errno));
  };
  put(csvHeader());
  try {
    simulateWalk(model, [&](const FrameData& frame) { put(csvRow(frame)); });
  } catch (const ReachLostError& e) {
    throw reachLost(e);
  }
  std::rewind(buffer.get());
  char block[1 << 16];
  std::size_t count = 0;
  while ((count = std::fread(block, 1, sizeof block, buffer.get())) > 0)
    std::cout.write(block, count);
  std::cout.flush();
  if (std::ferror(buffer.get()) || !std::cout)
    throw RuntimeFailure("--csv -: write error on standard output");
}

void writeToFile(const GaitModel& model, const std::string& path) {
  ReplacingFile file(path);
  int frames = 0;
  writeCsvHeader(file.stream());
  try {
    simulateWalk(model, [&](const FrameData& frame) {
      writeCsvRow(file.stream(), frame);
      ++frames;
    });
  } catch (const ReachLostError& e) {
    throw reachLost(e);
  }
  file.commit();
  const int cycles = model.parameters().cycles;
  std::cerr << "gaitscope: wrote " << frames << " frames (" << cycles
            << (cycles == 1 ? " cycle" : " cycles") << ", solver "
            << toString(model.parameters().solver) << ") to " << path << "\n";
}

} // namespace

void registerSimulateCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    std::string csvPath;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "simulate", "Run the walk and write one CSV row per frame (angles in degrees, metres)");
  addConfigOptions(*command, options->config);
  command
      ->add_option("--csv", options->csvPath,
                   "Output CSV file ('-' for standard output); replaced only when the run "
                   "succeeds")
      ->type_name("FILE")
      ->required();
  command->callback([options] {
    const GaitModel model = loadModel(options->config);
    if (options->csvPath == "-")
      writeToStdout(model);
    else
      writeToFile(model, options->csvPath);
  });
}

} // namespace gaitscope::app
