// The messages of the commands that need VTK (export, render), through the executable: the
// reports go to stderr and count their files right (cli_messages_test.cpp has the rest;
// this program is built only with VTK).
#include <cstdlib>

#include "cli_support.h"

namespace gaitscope::testing {
namespace {

class CliMessages : public CliTest {};

// Results go to stdout, reports (what was written where) to stderr.
TEST_F(CliMessages, ExportReportsGoToStderr) {
  const CommandResult exported = run({"export", "--set", "cycles=1", "--out", "walk"});
  ASSERT_EQ(exported.exitCode, 0) << exported.err;
  EXPECT_EQ(exported.out, "");
  EXPECT_NE(exported.err.find("wrote 109 frames to walk/"), std::string::npos) << exported.err;
  EXPECT_NE(exported.err.find("open_in_paraview.py"), std::string::npos) << exported.err;
}

TEST_F(CliMessages, RenderCountsItsFilesInTheRightNumber) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "render needs an X display: run under xvfb-run -a";
  const CommandResult one = run(
      {"render", "--view", "skeleton", "--size", "64x64", "--frames", "0:0:1", "--out", "one/"});
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_EQ(one.out, "");
  EXPECT_NE(one.err.find("wrote 1 PNG file to"), std::string::npos) << one.err;
  const CommandResult two = run(
      {"render", "--view", "skeleton", "--size", "64x64", "--frames", "0:1:1", "--out", "two/"});
  ASSERT_EQ(two.exitCode, 0) << two.err;
  EXPECT_NE(two.err.find("wrote 2 PNG files to"), std::string::npos) << two.err;
}

} // namespace
} // namespace gaitscope::testing
