#pragma once
// Shared helpers of the atlas tests: scratch folders, running the executable (also under
// mpirun), reading the atlas files back with VTK's readers and an RFC 4180 CSV parser.

#include <filesystem>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "gaitscope/sweep/atlas.h"
#include "shell_support.h"

class vtkImageData;

namespace gaitscope::atlastest {

/// A fresh empty folder under the build tree; remove it in TearDown.
std::filesystem::path makeScratchFolder(const std::string& label);
using gaitscope::testing::CommandResult;
using gaitscope::testing::gaitscopeCommand;
using gaitscope::testing::listFolder;
using gaitscope::testing::readText;
using gaitscope::testing::shellQuote;
/// Runs `command` through /bin/sh, stdout/stderr captured, stdin from /dev/null.
CommandResult runShell(const std::string& command);
/// `mpirun -np K --oversubscribe` with what OpenMPI needs to run as root in a container.
std::string mpirunCommand(int processes);

/// Image data read with vtkXMLImageDataReader (.vti) or vtkXMLPImageDataReader (.pvti).
vtkSmartPointer<vtkImageData> readImage(const std::filesystem::path& path);

/// atlas.csv: header and rows of text fields (quotes removed).
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const; ///< fails the test when missing
};
CsvTable parseCsv(const std::string& text);

/// Equal, or both NaN.
inline bool sameNumber(double a, double b) {
  return a == b || (a != a && b != b);
}

} // namespace gaitscope::atlastest
