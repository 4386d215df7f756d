#pragma once
// Runs the real gaitscope executable (GAITSCOPE_EXE) in a fresh temporary directory per test,
// capturing its exit code, standard output and standard error.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace gaitscope::testing {

struct CommandResult {
  int exitCode = -1;
  std::string out; ///< standard output
  std::string err; ///< standard error
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::filesystem::path sourcePath(const std::string& relative) {
  return std::filesystem::path(GAITSCOPE_SOURCE_DIR) / relative;
}

/// Lines of a text, without their line ends (a final empty line is not counted).
inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

class CliTest : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "gaitscope-cli-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << "cannot create a temporary directory";
    directory_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }

  /// The test's working directory (the command runs there).
  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path file(const std::string& name) const { return directory_ / name; }

  /// Runs `gaitscope args...` in directory(); arguments are passed verbatim (shell-quoted).
  CommandResult run(const std::vector<std::string>& args) const {
    // Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
    std::string command = "cd ";
    command.append(shellQuote(directory_.string()))
        .append(" && ")
        .append(shellQuote(GAITSCOPE_EXE));
    for (const std::string& arg : args)
      command.append(" ").append(shellQuote(arg));
    const auto outPath = directory_ / ".stdout";
    const auto errPath = directory_ / ".stderr";
    command.append(" >").append(shellQuote(outPath.string()));
    command.append(" 2>").append(shellQuote(errPath.string())).append(" </dev/null");
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readText(outPath);
    result.err = readText(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return result;
  }

  /// Runs a /bin/sh script in directory(), with $GAITSCOPE naming the executable; its
  /// standard output and error are captured like run()'s (stdin from /dev/null).
  CommandResult runScript(const std::string& script) const {
    const auto outPath = directory_ / ".stdout";
    const auto errPath = directory_ / ".stderr";
    std::string command = "cd ";
    command.append(shellQuote(directory_.string()))
        .append(" && GAITSCOPE=")
        .append(shellQuote(GAITSCOPE_EXE))
        .append(" && export GAITSCOPE && { ")
        .append(script)
        .append("\n} >")
        .append(shellQuote(outPath.string()))
        .append(" 2>")
        .append(shellQuote(errPath.string()))
        .append(" </dev/null");
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = readText(outPath);
    result.err = readText(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return result;
  }

  /// Names of the files in directory(), sorted.
  std::vector<std::string> listFiles() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(directory_))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

private:
  static std::string shellQuote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text)
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
  }

  std::filesystem::path directory_;
};

} // namespace gaitscope::testing
