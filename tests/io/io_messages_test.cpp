// io's messages name inputs in the library's own terms; the front end adds its flags: an
// override is named by the caller's label, a folder that could be replaced says so by its
// remedy, not by a flag.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gaitscope/io/config.h"
#include "gaitscope/io/output_target.h"

using namespace gaitscope::io;
namespace fs = std::filesystem;

namespace {

std::string usageMessage(const std::vector<std::string>& sets, const std::string& label) {
  try {
    loadModelFromText(std::nullopt, "", sets, label);
  } catch (const UsageError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no UsageError";
  return {};
}

TEST(IoMessages, AnOverrideIsNamedByTheCallersLabel) {
  EXPECT_EQ(usageMessage({"lean.c2"}, "set"),
            "set \"lean.c2\": expected key=value with the key as a JSON path, e.g. set "
            "lean.c2=-500");
  EXPECT_EQ(usageMessage({"lean.c2"}, "--set"),
            "--set \"lean.c2\": expected key=value with the key as a JSON path, e.g. --set "
            "lean.c2=-500");
  EXPECT_EQ(usageMessage({"nope=1"}, "option").rfind("option nope=1: unknown key \"nope\"", 0), 0u);
  // The default label, as ConfigOptions has it.
  EXPECT_EQ(ConfigOptions{}.setLabel, "set");
  EXPECT_EQ(usageMessage({"=1"}, ConfigOptions{}.setLabel).rfind("set \"=1\": ", 0), 0u);
}

class OutputFolderMessages : public ::testing::Test {
protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitscope-io-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  /// The error checkOutputFolder throws, or nullopt when it accepts.
  std::optional<OutputTargetError> check(const fs::path& target, ExistingFolder existing) {
    try {
      checkOutputFolder(target, existing);
    } catch (const OutputTargetError& e) {
      return e;
    }
    return std::nullopt;
  }
  fs::path dir_;
};

TEST_F(OutputFolderMessages, AnExistingFolderSaysReplacingWouldDoWithoutNamingAFlag) {
  fs::create_directory(dir_ / "empty");
  fs::create_directory(dir_ / "full");
  std::ofstream(dir_ / "full" / "f") << "x";
  std::ofstream(dir_ / "file") << "x";

  const auto refused = check(dir_ / "empty", ExistingFolder::Refuse);
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->remedy(), OutputTargetError::Remedy::AllowReplacing);
  EXPECT_NE(std::string(refused->what()).find(": the folder already exists"), std::string::npos);
  EXPECT_EQ(std::string(refused->what()).find("--"), std::string::npos) << refused->what();

  EXPECT_FALSE(check(dir_ / "empty", ExistingFolder::ReplaceIfEmpty));
  const auto full = check(dir_ / "full", ExistingFolder::ReplaceIfEmpty);
  ASSERT_TRUE(full);
  EXPECT_EQ(full->remedy(), OutputTargetError::Remedy::AllowReplacing);
  EXPECT_NE(std::string(full->what()).find(": the folder is not empty"), std::string::npos);
  EXPECT_FALSE(check(dir_ / "full", ExistingFolder::Replace));

  // A file is never replaced by a folder: no remedy.
  const auto file = check(dir_ / "file", ExistingFolder::Replace);
  ASSERT_TRUE(file);
  EXPECT_EQ(file->remedy(), OutputTargetError::Remedy::None);
}

} // namespace
