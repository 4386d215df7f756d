#pragma once
// The fixture of the command-line atlas tests (atlas_cli_test.cpp, atlas_mpi_test.cpp): a
// scratch folder and `gaitscope atlas` run in it.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "atlas_test_support.h"

namespace gaitscope::atlastest {

/// A small atlas (4 x 3 cells of one cycle) that every command-line test can afford.
inline constexpr const char* kSweeps =
    "--set cycles=1 --sweep theta_max_deg=15:30:4 --sweep step_length=0.6:0.8:3";

class AtlasCli : public ::testing::Test {
protected:
  void SetUp() override { parent_ = makeScratchFolder("cli"); }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(parent_, ignored);
  }
  /// `[prefix] gaitscope atlas <arguments>` in the scratch folder.
  CommandResult atlas(const std::string& arguments, const std::string& prefix = "") const {
    return runShell("cd " + shellQuote(parent_.string()) + " && " + prefix + " " +
                    gaitscopeCommand() + " atlas " + arguments);
  }
  CommandResult gaitscope(const std::string& arguments) const {
    return runShell("cd " + shellQuote(parent_.string()) + " && " + gaitscopeCommand() + " " +
                    arguments);
  }
  std::filesystem::path parent_;
};

} // namespace gaitscope::atlastest
