#pragma once
// Shared helpers of the export tests: a small exported walk (written once per test
// program), VTK readers, text parsing and running the gaitscope executable.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "shell_support.h"

class vtkDataObject;
class vtkImageData;
class vtkPolyData;

namespace gaitscope::exporttest {

/// Parameters of the small walks used by the tests (one cycle; optionally with a turn).
params::GaitParameters smallWalk(bool withTurn = false);

/// An export of a walk, written once and shared by the tests of a program, with the
/// core's frames for the same parameters.
struct ExportedWalk {
  std::filesystem::path folder;
  params::GaitParameters parameters;
  std::vector<solver::FrameData> frames;
};
const ExportedWalk& exportedWalk(bool withTurn = false);

/// A fresh empty folder under the build tree, removed by the caller's fixture.
std::filesystem::path makeScratchFolder(const std::string& label);

vtkSmartPointer<vtkPolyData> readPolyData(const std::filesystem::path& path);
vtkSmartPointer<vtkImageData> readImageData(const std::filesystem::path& path);
/// Field data value (tuple 0, component 0) of a named array; fails the test if missing.
double fieldValue(vtkDataObject* data, const char* name);

using gaitscope::testing::readText;
using gaitscope::testing::splitLines;
std::vector<std::string> split(const std::string& line, char separator);
/// strtod of the whole string; fails the test on trailing characters.
double parseNumber(const std::string& text);

/// A table with a header row: column name -> values per row.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t column(const std::string& name) const; ///< fails the test when missing
};
Table parseCsv(const std::string& text);

/// One <DataSet> of a .pvd, parsed with VTK's XML parser.
struct PvdEntry {
  double timestep = 0.0;
  int part = -1;
  std::string file;
};
std::vector<PvdEntry> parsePvd(const std::filesystem::path& path);

using gaitscope::testing::CommandResult;
using gaitscope::testing::gaitscopeCommand;
using gaitscope::testing::listFolder;
using gaitscope::testing::shellQuote;
/// Runs `command` through /bin/sh with stdout/stderr captured and stdin from /dev/null.
CommandResult runShell(const std::string& command);

inline constexpr double kDegreesPerRadian = 57.295779513082320876798154814105;

} // namespace gaitscope::exporttest
