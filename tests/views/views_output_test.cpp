// The output conventions every command writes by (gaitscope_views/output_target.h,
// signal_cleanup.h, vtk_messages.h), without a display: where a name leads, what a failed or
// interrupted write leaves behind, and VTK's messages as one gaitscope line.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPNGReader.h>
#include <vtkSetGet.h>

#include "gaitscope/io/output_target.h"
#include "gaitscope/io/signal_cleanup.h"
#include "gaitscope_views/vtk_messages.h"

using namespace gaitscope::io;

namespace gaitscope::views {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

class OutputTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitscope-output-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    folder_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(folder_, ignored);
  }
  fs::path at(const std::string& name) const { return folder_ / name; }
  /// Entries of the test folder, sorted (hidden ones included).
  std::vector<std::string> entries(const fs::path& folder = {}) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder.empty() ? folder_ : folder))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path folder_;
};

template <class Error, class Body> std::string messageOf(Body&& body) {
  try {
    body();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type";
  return {};
}

TEST_F(OutputTest, RegularAndNewFilesAreReplacedLinksFollowedEverythingElseWrittenDirectly) {
  writeText(at("old.csv"), "old");
  EXPECT_EQ(resolveOutput(at("old.csv")).kind, ResolvedOutput::Kind::Replace);
  const ResolvedOutput fresh = resolveOutput(at("new.csv"));
  EXPECT_EQ(fresh.kind, ResolvedOutput::Kind::Replace);
  EXPECT_EQ(fresh.path, at("new.csv"));

  // A chain of links (one relative, one absolute) leads to the file that is replaced.
  fs::create_directory(at("data"));
  fs::create_symlink("data/real.csv", at("first"));
  fs::create_symlink(at("first"), at("second"));
  const ResolvedOutput linked = resolveOutput(at("second"));
  EXPECT_EQ(linked.kind, ResolvedOutput::Kind::Replace);
  EXPECT_EQ(linked.path.lexically_normal(), at("data/real.csv")); // dangling: created there

  EXPECT_EQ(resolveOutput("/dev/null").kind, ResolvedOutput::Kind::Direct);
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  EXPECT_EQ(resolveOutput(at("fifo")).kind, ResolvedOutput::Kind::Direct);
  const ResolvedOutput out = resolveOutput("/dev/stdout");
  EXPECT_EQ(out.kind, ResolvedOutput::Kind::Direct);
  EXPECT_EQ(out.descriptor, 1);
  EXPECT_EQ(resolveOutput("/dev/fd/7").descriptor, 7);
  EXPECT_EQ(resolveOutput("/proc/self/fd/2").descriptor, 2);
  fs::create_symlink("/dev/stderr", at("to-stderr"));
  EXPECT_EQ(resolveOutput(at("to-stderr")).descriptor, 2);
}

TEST_F(OutputTest, NamesThatCannotBeUsedAreTargetErrorsNamingTheProblem) {
  fs::create_directory(at("folder"));
  writeText(at("plain"), "x");
  fs::create_symlink(at("loop-b"), at("loop-a"));
  fs::create_symlink(at("loop-a"), at("loop-b"));
  const auto problem = [](const fs::path& name) {
    return messageOf<OutputTargetError>([&] { resolveOutput(name); });
  };
  EXPECT_NE(problem(at("folder")).find("is a folder"), std::string::npos);
  EXPECT_NE(problem(at("missing/deeper/x.csv"))
                .find("the folder '" + at("missing/deeper").string() + "' does not exist"),
            std::string::npos);
  EXPECT_NE(problem(at("plain/x.csv")).find("'" + at("plain").string() + "' is not a folder"),
            std::string::npos);
  EXPECT_NE(problem(at("loop-a")).find("symbolic links"), std::string::npos);
  EXPECT_NE(problem("").find("empty"), std::string::npos);
  EXPECT_NE(problem(at("x") / "").find("ends in '/'"), std::string::npos);
}

TEST_F(OutputTest, AFileAppearsOnlyWhenCommittedAndKeepsTheModeOfTheOneItReplaces) {
  writeText(at("walk.csv"), "old");
  ::chmod(at("walk.csv").c_str(), 0640);
  {
    OutputFile file(at("walk.csv"));
    EXPECT_TRUE(file.replacesTarget());
    file.write("new");
    EXPECT_EQ(readText(at("walk.csv")), "old");
    EXPECT_EQ(entries().size(), 2u); // the target and its hidden temporary
  }                                  // not committed: the temporary goes, the target stays
  EXPECT_EQ(entries(), std::vector<std::string>{"walk.csv"});
  EXPECT_EQ(readText(at("walk.csv")), "old");

  OutputFile file(at("walk.csv"));
  file.write(std::string(200000, 'x')); // more than the buffer
  file.write("end");
  file.commit();
  EXPECT_EQ(readText(at("walk.csv")), std::string(200000, 'x') + "end");
  EXPECT_EQ(entries(), std::vector<std::string>{"walk.csv"});
  struct stat status {};
  ASSERT_EQ(::stat(at("walk.csv").c_str(), &status), 0);
  EXPECT_EQ(status.st_mode & 07777, 0640u);
}

TEST_F(OutputTest, ALinkIsKeptAndItsTargetReplaced) {
  fs::create_directory(at("data"));
  writeText(at("data/real.csv"), "old");
  fs::create_symlink("data/real.csv", at("link.csv"));
  writeOutputFile(at("link.csv"), "new");
  EXPECT_TRUE(fs::is_symlink(at("link.csv")));
  EXPECT_EQ(fs::read_symlink(at("link.csv")), "data/real.csv");
  EXPECT_EQ(readText(at("data/real.csv")), "new");
  EXPECT_EQ(entries(at("data")), std::vector<std::string>{"real.csv"});
}

TEST_F(OutputTest, WriteErrorsCarryTheOsReasonAndDevicesAreNeverReplaced) {
  const std::string full = messageOf<OutputWriteError>([] {
    OutputFile file("/dev/full");
    EXPECT_FALSE(file.replacesTarget());
    file.write("x");
    file.commit();
  });
  EXPECT_NE(full.find("'/dev/full': cannot write: No space left on device"), std::string::npos)
      << full;
  struct stat status {};
  ASSERT_EQ(::stat("/dev/full", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));

  // The OS refuses a new entry (procfs, even to root): reported as a write error.
  const std::string refused =
      messageOf<OutputWriteError>([] { OutputFile("/proc/gaitscope.csv"); });
  EXPECT_NE(refused.find("cannot create a file in '/proc'"), std::string::npos) << refused;
}

TEST_F(OutputTest, AClosedReaderIsReportedAsSuchNotAsAFailure) {
  installSignalCleanup(); // SIGPIPE ignored: the write sees EPIPE
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  ::close(ends[0]);
  const std::string name = "/dev/fd/" + std::to_string(ends[1]);
  const std::string message = messageOf<OutputReaderClosed>([&] {
    OutputFile file(name);
    file.write("x");
    file.commit();
  });
  EXPECT_NE(message.find("the reader closed the pipe"), std::string::npos) << message;
  ::close(ends[1]);
}

TEST_F(OutputTest, WriteThroughGivesANameWhoseBytesAreChecked) {
  OutputFile file(at("movie.ogv"));
  file.writeThrough([](const fs::path& name) {
    std::FILE* stream = std::fopen(name.c_str(), "wb");
    ASSERT_NE(stream, nullptr);
    for (int i = 0; i < 1000; ++i)
      std::fputs("0123456789", stream);
    std::fclose(stream);
  });
  EXPECT_FALSE(fs::exists(at("movie.ogv")));
  file.commit();
  EXPECT_EQ(fs::file_size(at("movie.ogv")), 10000u);

  // A writer that ignores its own write errors (like vtkOggTheoraWriter) still fails.
  const std::string message = messageOf<OutputWriteError>([] {
    OutputFile full("/dev/full");
    full.writeThrough([](const fs::path& name) {
      std::FILE* stream = std::fopen(name.c_str(), "wb");
      std::fputs("lost", stream);
      std::fclose(stream);
    });
  });
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
}

TEST_F(OutputTest, AFolderAppearsWholeAndReplacesOnlyWhatItMay) {
  fs::create_directory(at("empty"));
  fs::create_directory(at("full"));
  writeText(at("full/keep.txt"), "mine");
  writeText(at("file"), "a file");
  const auto refused = [](const fs::path& target, ExistingFolder existing) {
    return messageOf<OutputTargetError>([&] { checkOutputFolder(target, existing); });
  };
  // The library says what is wrong and that replacing would help, never a flag: the
  // command line adds its own "pass --force" (app/output_errors.cpp).
  const auto remedy = [](const fs::path& target, ExistingFolder existing) {
    try {
      checkOutputFolder(target, existing);
    } catch (const OutputTargetError& e) {
      return e.remedy();
    }
    return OutputTargetError::Remedy::None;
  };
  const std::string exists = refused(at("empty"), ExistingFolder::Refuse);
  EXPECT_NE(exists.find("the folder already exists"), std::string::npos) << exists;
  EXPECT_EQ(exists.find("--"), std::string::npos) << exists;
  EXPECT_EQ(remedy(at("empty"), ExistingFolder::Refuse), OutputTargetError::Remedy::AllowReplacing);
  EXPECT_NE(refused(at("full"), ExistingFolder::ReplaceIfEmpty).find("not empty"),
            std::string::npos);
  EXPECT_EQ(remedy(at("full"), ExistingFolder::ReplaceIfEmpty),
            OutputTargetError::Remedy::AllowReplacing);
  EXPECT_EQ(remedy(at("file"), ExistingFolder::Replace), OutputTargetError::Remedy::None);
  EXPECT_NE(refused(at("file"), ExistingFolder::Replace).find("not a folder"), std::string::npos);
  EXPECT_NE(refused(at("missing/out"), ExistingFolder::Replace).find("does not exist"),
            std::string::npos);
  EXPECT_NO_THROW(checkOutputFolder(at("empty"), ExistingFolder::ReplaceIfEmpty));

  {
    OutputFolder abandoned(at("new"), ExistingFolder::Refuse);
    writeOutputFile(abandoned.path() / "a.txt", "a");
  } // not committed: nothing left
  EXPECT_EQ(entries(), (std::vector<std::string>{"empty", "file", "full"}));

  OutputFolder replacing(at("full"), ExistingFolder::Replace);
  OutputFile inside = OutputFile::insideTemporaryFolder(replacing.path() / "b.txt");
  inside.write("b");
  inside.commit();
  EXPECT_EQ(readText(at("full/keep.txt")), "mine"); // untouched until the commit
  EXPECT_EQ(replacing.commit(), "");
  EXPECT_EQ(entries(at("full")), std::vector<std::string>{"b.txt"});
  EXPECT_EQ(entries(), (std::vector<std::string>{"empty", "file", "full"})); // old one gone
}

TEST_F(OutputTest, AFolderBehindALinkIsReplacedAndTheLinkKept) {
  fs::create_directory(at("real"));
  writeText(at("real/old.txt"), "old");
  fs::create_symlink("real", at("link"));
  OutputFolder folder(at("link"), ExistingFolder::Replace);
  writeOutputFile(folder.path() / "new.txt", "new");
  folder.commit();
  EXPECT_TRUE(fs::is_symlink(at("link")));
  EXPECT_EQ(entries(at("real")), std::vector<std::string>{"new.txt"});
  EXPECT_EQ(entries(), (std::vector<std::string>{"link", "real"}));
}

/// Runs `body` in a child process and returns its wait status.
template <class Body> int inChild(Body&& body) {
  const pid_t child = ::fork();
  if (child == 0) {
    body();
    std::_Exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

TEST_F(OutputTest, EachCleanupSignalRemovesTheTemporariesAndEndsWithThatSignal) {
  for (int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    SCOPED_TRACE(signal);
    writeText(at("walk.csv"), "old");
    const int status = inChild([&] {
      ::signal(signal, SIG_DFL); // as a user's shell would start it
      struct rlimit noCore {};
      ::setrlimit(RLIMIT_CORE, &noCore); // SIGQUIT's default action dumps core
      installSignalCleanup();
      OutputFile file(at("walk.csv"));
      file.write("partial");
      OutputFolder folder(at("export"), ExistingFolder::Refuse);
      fs::create_directories(folder.path() / "frames" / "deeper");
      writeOutputFile(folder.path() / "frames" / "frame_000000.vtp", "frame");
      writeOutputFile(folder.path() / "frames" / "deeper" / "x", "x");
      ::raise(signal);
      std::_Exit(42); // not reached
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << status;
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_EQ(entries(), std::vector<std::string>{"walk.csv"});
    EXPECT_EQ(readText(at("walk.csv")), "old");
  }
}

TEST_F(OutputTest, ASignalIgnoredAtStartStaysIgnoredAndFileSizeLimitsBecomeErrors) {
  const int status = inChild([&] {
    ::signal(SIGINT, SIG_IGN); // nohup, a background job of a script
    installSignalCleanup();
    ::raise(SIGINT);
    struct rlimit limit {};
    limit.rlim_cur = limit.rlim_max = 1000; // bytes
    ::setrlimit(RLIMIT_FSIZE, &limit);
    try {
      OutputFile file(at("big.csv"));
      file.write(std::string(5000, 'x'));
      file.commit();
    } catch (const OutputWriteError& e) {
      std::_Exit(std::string(e.what()).find("File too large") != std::string::npos ? 7 : 8);
    }
    std::_Exit(9);
  });
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_TRUE(entries().empty());
}

TEST(VtkMessages, AVtkErrorBecomesOneGaitscopeLineOrIsCaptured) {
  EXPECT_EQ(vtkMessageLine("ERROR: In /build/vtk/IO/Image/vtkPNGReader.cxx, line 123\n"
                           "vtkPNGReader (0x55d0c1a2b3c0): Unable to open file /x.png\n\n"),
            "Unable to open file /x.png");
  EXPECT_EQ(vtkMessageLine("Generic Warning: In f.cxx, line 9\nCould not open\n/a b.\n\n"),
            "Could not open /a b.");

  routeVtkMessages();
  std::string captured;
  {
    VtkMessageCapture capture;
    vtkNew<vtkPNGReader> reader;
    reader->SetFileName("/nonexistent/gaitscope.png");
    reader->Update();
    captured = capture.last();
  }
  EXPECT_NE(captured.find("/nonexistent/gaitscope.png"), std::string::npos) << captured;

  // Outside a capture: one line on standard error, none of VTK's own decoration.
  const fs::path log = fs::temp_directory_path() / ("gaitscope-vtk-" + std::to_string(::getpid()));
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  const int file = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(file, STDERR_FILENO);
  {
    vtkNew<vtkPNGReader> reader; // what VTK's readers and writers raise
    vtkErrorWithObjectMacro(reader, "Unable to open file /nonexistent/gaitscope.png");
    vtkGenericWarningMacro("Could not open /x.ogv.");
  }
  std::fflush(stderr);
  ::dup2(saved, STDERR_FILENO);
  ::close(saved);
  ::close(file);
  const std::string text = readText(log);
  fs::remove(log);
  EXPECT_EQ(text, "gaitscope: VTK error: Unable to open file /nonexistent/gaitscope.png\n"
                  "gaitscope: VTK warning: Could not open /x.ogv.\n");
  EXPECT_EQ(text.find("ERR|"), std::string::npos) << text;
  EXPECT_EQ(text.find("(0x"), std::string::npos) << text;
  EXPECT_EQ(text.find(".cxx"), std::string::npos) << text;
}

} // namespace
} // namespace gaitscope::views
