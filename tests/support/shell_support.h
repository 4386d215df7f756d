#pragma once
// Running shell commands from tests, shared by every test folder (header only): the result
// of a command, quoting, running with standard output and error captured, reading files.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace gaitscope::testing {

struct CommandResult {
  int exitCode = -1; ///< the shell's exit code; -1 when it did not exit normally
  std::string out;   ///< standard output
  std::string err;   ///< standard error
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Lines of a text, without their line ends (a final empty line is not counted).
inline std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

/// A CSV's columns of numbers by header name (a cell that is not a number becomes NaN).
inline std::map<std::string, std::vector<double>>
readCsvColumns(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');)
    names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::size_t i = 0;
    for (std::string cell; std::getline(row, cell, ','); ++i) {
      char* end = nullptr;
      const double value = std::strtod(cell.c_str(), &end);
      columns[names.at(i)].push_back(*end == '\0' && !cell.empty() ? value : std::nan(""));
    }
  }
  return columns;
}

/// Single-quotes a word for /bin/sh.
inline std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

/// The gaitscope executable under test (GAITSCOPE_EXE), quoted for the shell.
inline std::string gaitscopeCommand() {
  return shellQuote(GAITSCOPE_EXE);
}

/// The sanitized suite's reports (scripts/test-sanitized: ASAN_OPTIONS log_path=P, exit code
/// 86), so that a test that sees a child end with 86 can say why: the text of every report
/// file P.* there is, or "" outside that suite.
inline std::string sanitizerReports() {
  const char* options = std::getenv("ASAN_OPTIONS");
  const std::string text = options ? options : "";
  const std::size_t at = text.find("log_path=");
  if (at == std::string::npos)
    return "";
  std::string path = text.substr(at + 9);
  const std::filesystem::path prefix = path.substr(0, path.find(':'));
  std::string reports;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(prefix.parent_path(), error))
    if (entry.path().filename().string().rfind(prefix.filename().string() + ".", 0) == 0)
      reports += "== " + entry.path().string() + "\n" + readText(entry.path());
  return reports;
}

/// Runs `command` through /bin/sh in a subshell, stdin from /dev/null, its standard output
/// and error captured in two files of `scratch` (an existing folder), removed afterwards.
inline CommandResult runCaptured(const std::string& command, const std::filesystem::path& scratch) {
  const auto outPath = scratch / ".stdout";
  const auto errPath = scratch / ".stderr";
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chains of operator+ here.
  std::string full = "(";
  full.append(command)
      .append("\n) >")
      .append(shellQuote(outPath.string()))
      .append(" 2>")
      .append(shellQuote(errPath.string()))
      .append(" </dev/null");
  const int status = std::system(full.c_str());
  CommandResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readText(outPath);
  result.err = readText(errPath);
  if (result.exitCode == 86) // a sanitizer stopped the command: its report is in a file
    result.err += sanitizerReports();
  std::error_code ignored;
  std::filesystem::remove(outPath, ignored);
  std::filesystem::remove(errPath, ignored);
  return result;
}

/// True when `program` is found on PATH.
inline bool onPath(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

/// Names of the entries of a folder, sorted (hidden ones included); empty if it is missing.
inline std::vector<std::string> listFolder(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

} // namespace gaitscope::testing
