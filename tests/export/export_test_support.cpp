#include "export_test_support.h"

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

#include <gtest/gtest.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_export/export.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::exporttest {

namespace {

std::vector<fs::path>& sharedFolders() {
  static std::vector<fs::path> folders;
  return folders;
}

/// Removes the shared exports after the run, or keeps them for inspection when a test failed.
class SharedExportCleanup : public ::testing::Environment {
public:
  void TearDown() override {
    for (const fs::path& folder : sharedFolders()) {
      if (::testing::UnitTest::GetInstance()->Failed()) {
        std::printf("export kept for inspection: %s\n", folder.string().c_str());
      } else {
        std::error_code ignored;
        fs::remove_all(folder, ignored);
      }
    }
  }
};

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new SharedExportCleanup);

} // namespace

GaitParameters smallWalk(bool withTurn) {
  GaitParameters parameters;
  parameters.cycles = withTurn ? 2 : 1;
  if (withTurn) {
    parameters.reverseAtCycle = 1;
  }
  return parameters;
}

fs::path makeScratchFolder(const std::string& label) {
  const fs::path root = fs::path(GAITSCOPE_BINARY_DIR) / "test-output" / "export";
  fs::create_directories(root);
  std::string pattern = (root / (label + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    ADD_FAILURE() << "cannot create a scratch folder in " << root;
    return {};
  }
  return pattern;
}

const ExportedWalk& exportedWalk(bool withTurn) {
  static std::map<bool, ExportedWalk> walks;
  auto found = walks.find(withTurn);
  if (found != walks.end()) {
    return found->second;
  }
  ExportedWalk walk;
  walk.parameters = smallWalk(withTurn);
  const GaitModel model(walk.parameters);
  walk.frames = simulateWalk(model);
  const fs::path scratch = makeScratchFolder(withTurn ? "turn" : "walk");
  sharedFolders().push_back(scratch);
  walk.folder = scratch / "export";
  views::exportWalk(model, walk.folder);
  return walks.emplace(withTurn, std::move(walk)).first->second;
}

vtkSmartPointer<vtkPolyData> readPolyData(const fs::path& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u) << path;
  vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
  return data;
}

vtkSmartPointer<vtkImageData> readImageData(const fs::path& path) {
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u) << path;
  vtkSmartPointer<vtkImageData> data = reader->GetOutput();
  return data;
}

double fieldValue(vtkDataObject* data, const char* name) {
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (array == nullptr || array->GetNumberOfTuples() < 1) {
    ADD_FAILURE() << "field data array " << name << " is missing";
    return 0.0;
  }
  return array->GetComponent(0, 0);
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true) {
    const auto end = line.find(separator, start);
    parts.push_back(line.substr(start, end - start));
    if (end == std::string::npos) {
      return parts;
    }
    start = end + 1;
  }
}

double parseNumber(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  EXPECT_TRUE(!text.empty() && end == text.c_str() + text.size())
      << "not a number: '" << text << "'";
  return value;
}

std::size_t Table::column(const std::string& name) const {
  const auto found = std::find(columns.begin(), columns.end(), name);
  if (found == columns.end()) {
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  return static_cast<std::size_t>(found - columns.begin());
}

Table parseCsv(const std::string& text) {
  Table table;
  const std::vector<std::string> lines = splitLines(text);
  if (lines.empty()) {
    ADD_FAILURE() << "empty CSV";
    return table;
  }
  table.columns = split(lines[0], ',');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const std::string& cell : split(lines[i], ',')) {
      if (cell == "regular" || cell == "singular") { // branch_r / branch_l
        row.push_back(cell == "singular" ? 1.0 : 0.0);
      } else {
        row.push_back(parseNumber(cell));
      }
    }
    EXPECT_EQ(row.size(), table.columns.size()) << "CSV line " << i + 1;
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::vector<PvdEntry> parsePvd(const fs::path& path) {
  std::vector<PvdEntry> entries;
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.string().c_str());
  if (parser->Parse() == 0) {
    ADD_FAILURE() << "cannot parse " << path;
    return entries;
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (collection == nullptr) {
    ADD_FAILURE() << "no <Collection> in " << path;
    return entries;
  }
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* dataSet = collection->GetNestedElement(i);
    EXPECT_STREQ(dataSet->GetName(), "DataSet");
    const char* timestep = dataSet->GetAttribute("timestep");
    const char* part = dataSet->GetAttribute("part");
    const char* file = dataSet->GetAttribute("file");
    if (timestep == nullptr || part == nullptr || file == nullptr) {
      ADD_FAILURE() << "DataSet " << i << " lacks timestep, part or file";
      continue;
    }
    entries.push_back({parseNumber(timestep), std::atoi(part), file});
  }
  return entries;
}

CommandResult runShell(const std::string& command) {
  const fs::path scratch = fs::path(GAITSCOPE_BINARY_DIR) / "test-output" / "export";
  fs::create_directories(scratch);
  std::string pattern = (scratch / "run-XXXXXX").string();
  EXPECT_NE(::mkdtemp(pattern.data()), nullptr);
  CommandResult result = gaitscope::testing::runCaptured(command, pattern);
  std::error_code ignored;
  fs::remove_all(pattern, ignored);
  return result;
}

} // namespace gaitscope::exporttest
