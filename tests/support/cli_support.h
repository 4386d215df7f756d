#pragma once
// Runs the real gaitscope executable (GAITSCOPE_EXE) in a fresh temporary directory per test,
// capturing its exit code, standard output and standard error.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shell_support.h"

namespace gaitscope::testing {

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

inline std::filesystem::path sourcePath(const std::string& relative) {
  return std::filesystem::path(GAITSCOPE_SOURCE_DIR) / relative;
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
    return runCaptured(command, directory_);
  }

  /// Runs a /bin/sh script in directory(), with $GAITSCOPE naming the executable; its
  /// standard output and error are captured like run()'s (stdin from /dev/null).
  CommandResult runScript(const std::string& script) const {
    std::string command = "cd ";
    command.append(shellQuote(directory_.string()))
        .append(" && GAITSCOPE=")
        .append(shellQuote(GAITSCOPE_EXE))
        .append(" && export GAITSCOPE && { ")
        .append(script)
        .append("\n}");
    return runCaptured(command, directory_);
  }

  /// Names of the files in directory(), sorted.
  std::vector<std::string> listFiles() const { return listFolder(directory_); }

private:
  std::filesystem::path directory_;
};

} // namespace gaitscope::testing
