// Finding the installed data: the data folder of an installed executable is derived from
// its own path with the install layout (GNUInstallDirs' bin and share, passed to this test
// by CMake independently of the library), and a folder set by the program is looked in
// after $GAITSCOPE_DATA_DIR and before the configured prefix, each place once.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "gaitscope/io/data_paths.h"

using namespace gaitscope::io;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;

const fs::path kBin = GAITSCOPE_TEST_INSTALL_BINDIR;
const fs::path kData = GAITSCOPE_TEST_INSTALL_DATA_SUBDIR;

/// Restores the process-wide state these tests change.
class DataPaths : public ::testing::Test {
protected:
  void SetUp() override { ::unsetenv("GAITSCOPE_DATA_DIR"); }
  void TearDown() override {
    setInstalledDataDirectory({});
    ::unsetenv("GAITSCOPE_DATA_DIR");
  }
};

TEST_F(DataPaths, AnInstalledExecutableFindsTheDataFolderOfItsPrefix) {
  for (const fs::path prefix : {"/opt/gaitscope", "/usr", "/home/a b/.local", "/"}) {
    SCOPED_TRACE(prefix.string());
    EXPECT_EQ(installedDataDirectoryOf(prefix / kBin / "gaitscope"), prefix / kData);
  }
  // A path with "." and ".." parts is read as the folder it names.
  EXPECT_EQ(installedDataDirectoryOf(fs::path("/opt/x/tools/..") / kBin / "." / "gaitscope"),
            fs::path("/opt/x") / kData);
}

TEST_F(DataPaths, AnExecutableOutsideABinFolderIsNotAnInstallation) {
  EXPECT_EQ(installedDataDirectoryOf(GAITSCOPE_EXE), std::nullopt) << GAITSCOPE_EXE;
  EXPECT_EQ(installedDataDirectoryOf("/work/build/app/gaitscope"), std::nullopt);
  EXPECT_EQ(installedDataDirectoryOf(fs::path("/opt") / (kBin.string() + "x") / "gaitscope"),
            std::nullopt);
}

TEST_F(DataPaths, TheInstalledFolderComesAfterTheEnvironmentAndBeforeTheConfiguredPrefix) {
  const std::vector<fs::path> configured = dataDirectoryCandidates();
  ASSERT_EQ(configured.size(), 2u); // the configured prefix, the source tree
  EXPECT_EQ(configured.back(), fs::path(GAITSCOPE_SOURCE_DIR) / "data");

  setInstalledDataDirectory("/opt/moved/share/gaitscope");
  std::vector<fs::path> expected = {"/opt/moved/share/gaitscope"};
  expected.insert(expected.end(), configured.begin(), configured.end());
  EXPECT_EQ(dataDirectoryCandidates(), expected);
  EXPECT_EQ(normativeDataDirectoryCandidates().front(), "/opt/moved/share/gaitscope/normative");

  ::setenv("GAITSCOPE_DATA_DIR", "/elsewhere", 1);
  expected.insert(expected.begin(), "/elsewhere");
  EXPECT_EQ(dataDirectoryCandidates(), expected);

  // An empty path forgets the folder.
  ::unsetenv("GAITSCOPE_DATA_DIR");
  setInstalledDataDirectory({});
  EXPECT_EQ(dataDirectoryCandidates(), configured);
}

TEST_F(DataPaths, AFolderIsListedOnceEvenWhenNamedTwice) {
  const std::vector<fs::path> configured = dataDirectoryCandidates();
  // Installed into the configured prefix: the same place (however spelt), listed once, as
  // the installed folder.
  const fs::path installed = configured.front() / "." / "";
  setInstalledDataDirectory(installed);
  std::vector<fs::path> expected = configured;
  expected.front() = installed;
  EXPECT_EQ(dataDirectoryCandidates(), expected);
}

TEST_F(DataPaths, TheDataIsReadFromTheInstalledFolderFirst) {
  const fs::path installed =
      fs::temp_directory_path() / ("gaitscope-data-paths-" + std::to_string(::getpid()));
  fs::create_directories(installed / "normative");
  fs::copy_file(fs::path(GAITSCOPE_SOURCE_DIR) / "data" / "normative" /
                    std::string(kNormativeDataFileName),
                installed / "normative" / std::string(kNormativeDataFileName));
  setInstalledDataDirectory(installed);
  EXPECT_EQ(findNormativeDataDirectory(), installed / "normative");
  EXPECT_EQ(loadDefaultNormativeReference().classes.size(), 5u);
  // Without the file there, a later place (the configured prefix or the source tree) is used.
  fs::remove(installed / "normative" / std::string(kNormativeDataFileName));
  const auto later = findNormativeDataDirectory();
  ASSERT_TRUE(later.has_value());
  EXPECT_NE(*later, installed / "normative");
  fs::remove_all(installed);
}

} // namespace
} // namespace gaitscope::testing
