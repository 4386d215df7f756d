// `mpirun -np 1|2 gaitscope atlas`: the same bytes as one process, the pieces of atlas.pvti
// read back to the arrays of atlas.vti, usage errors said once by rank 0. Its own executable
// with the CTest label `mpi` (scripts/test-sanitized runs it with full malloc stacks, see
// tests/sanitizers/README.md).
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include "atlas_cli_fixture.h"

using namespace gaitscope::params;
using namespace gaitscope::sweep;

namespace fs = std::filesystem;
using namespace gaitscope::atlastest;

TEST_F(AtlasCli, OneAndTwoMpiRanksGiveIdenticalFiles) {
#if !GAITSCOPE_WITH_MPI
  GTEST_SKIP() << "this gaitscope is built without MPI (GAITSCOPE_WITH_MPI=OFF)";
#endif
  if (runShell("command -v mpirun").exitCode != 0)
    GTEST_SKIP() << "mpirun (openmpi-bin) is not installed";
  ASSERT_EQ(atlas(std::string(kSweeps) + " --out plain -q").exitCode, 0);
  const CommandResult one = atlas(std::string(kSweeps) + " --out one -q", mpirunCommand(1));
  ASSERT_EQ(one.exitCode, 0) << one.err;
  const CommandResult two = atlas(std::string(kSweeps) + " --out two", mpirunCommand(2));
  ASSERT_EQ(two.exitCode, 0) << two.err;
  EXPECT_NE(two.err.find("x 2 processes"), std::string::npos) << two.err;
  // Rank 0 alone prints the summary.
  EXPECT_EQ(two.err.find("wrote an atlas"), two.err.rfind("wrote an atlas")) << two.err;
  for (const char* name : {"atlas.csv", "atlas.vti", "README.txt", "open_in_paraview.py"}) {
    const std::string plain = readText(parent_ / "plain" / name);
    EXPECT_FALSE(plain.empty()) << name;
    EXPECT_EQ(readText(parent_ / "one" / name), plain) << name;
    EXPECT_EQ(readText(parent_ / "two" / name), plain) << name;
  }
  EXPECT_EQ(listFolder(parent_ / "two" / "atlas"),
            (std::vector<std::string>{"atlas_0.vti", "atlas_1.vti"}));
  const auto whole = readImage(parent_ / "two" / "atlas.vti");
  const auto pieces = readImage(parent_ / "two" / "atlas.pvti");
  ASSERT_EQ(whole->GetNumberOfPoints(), pieces->GetNumberOfPoints());
  ASSERT_EQ(whole->GetPointData()->GetNumberOfArrays(),
            pieces->GetPointData()->GetNumberOfArrays());
  for (int i = 0; i < whole->GetPointData()->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = whole->GetPointData()->GetArray(i);
    vtkDataArray* b = pieces->GetPointData()->GetArray(a->GetName());
    ASSERT_NE(b, nullptr) << a->GetName();
    for (vtkIdType p = 0; p < whole->GetNumberOfPoints(); ++p)
      EXPECT_TRUE(sameNumber(a->GetTuple1(p), b->GetTuple1(p))) << a->GetName() << " " << p;
  }
  // A usage error is reported once, by rank 0, and every rank exits 2 without output.
  const CommandResult bad = atlas("--sweep theta_max_deg=10:40:0 --out bad", mpirunCommand(2));
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_EQ(bad.err.find("--sweep 'theta_max_deg=10:40:0'"),
            bad.err.rfind("--sweep 'theta_max_deg=10:40:0'"))
      << bad.err;
  EXPECT_NE(bad.err.find("--sweep 'theta_max_deg=10:40:0'"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(parent_ / "bad"));
  // An existing folder is found by rank 0; every rank exits 2, and it is said once.
  const CommandResult exists = atlas(std::string(kSweeps) + " --out plain", mpirunCommand(2));
  EXPECT_EQ(exists.exitCode, 2) << exists.err;
  EXPECT_NE(exists.err.find("pass --force"), std::string::npos) << exists.err;
  EXPECT_EQ(exists.err.find("pass --force"), exists.err.rfind("pass --force")) << exists.err;
}
