// The Python literals the generated open_in_paraview.py scripts are written with: read back
// by Python's own parser (ast.literal_eval in /usr/bin/python3, Debian's base Python).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "gaitscope/io/paraview_script.h"

namespace {

using gaitscope::io::pythonList;
using gaitscope::io::pythonString;

/// What Python makes of `literal`: its repr() after ast.literal_eval, or "error".
std::string pythonReadBack(const std::string& literal) {
  // One file per process: ctest runs this file's tests in parallel processes.
  static int calls = 0;
  const std::string path = ::testing::TempDir() + "gaitscope_literal_" +
                           std::to_string(::getpid()) + "_" + std::to_string(++calls) + ".txt";
  if (FILE* out = std::fopen(path.c_str(), "wb")) {
    std::fwrite(literal.data(), 1, literal.size(), out);
    std::fclose(out);
  }
  const std::string command = "/usr/bin/python3 -c \"import ast,sys; "
                              "print(repr(ast.literal_eval(open(sys.argv[1]).read())), end='')\" " +
                              path + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
    return "error";
  std::string text;
  char block[256];
  for (std::size_t n; (n = std::fread(block, 1, sizeof block, pipe)) > 0;)
    text.append(block, n);
  const bool read = ::pclose(pipe) == 0;
  std::remove(path.c_str());
  return read ? text : "error";
}

TEST(ParaViewScript, StringsAreEscapedSoPythonReadsBackTheSameText) {
  EXPECT_EQ(pythonString("theta_max_deg"), "\"theta_max_deg\"");
  EXPECT_EQ(pythonString("a \"b\" \\c"), "\"a \\\"b\\\" \\\\c\"");
  // Python reads each back to the text it was made from ('...' is repr's quoting).
  EXPECT_EQ(pythonReadBack(pythonString("deg")), "'deg'");
  EXPECT_EQ(pythonReadBack(pythonString("say \"hi\"")), "'say \"hi\"'");
  EXPECT_EQ(pythonReadBack(pythonString("back\\slash")), "'back\\\\slash'");
}

TEST(ParaViewScript, ListsJoinTheirItemsInOrder) {
  const std::vector<std::string> keys = {"step_length", "theta \"max\""};
  EXPECT_EQ(pythonList(keys, pythonString), "[\"step_length\", \"theta \\\"max\\\"\"]");
  EXPECT_EQ(pythonReadBack(pythonList(keys, pythonString)), "['step_length', 'theta \"max\"']");
  EXPECT_EQ(pythonList(std::vector<int>{}, [](int n) { return std::to_string(n); }), "[]");
  EXPECT_EQ(pythonList(std::vector<int>{3, 1}, [](int n) { return std::to_string(n); }), "[3, 1]");
}

} // namespace
