#include "atlas_test_support.h"

#include <algorithm>
#include <cstdlib>

#include <gtest/gtest.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>

using namespace gaitscope::params;
using namespace gaitscope::sweep;

namespace fs = std::filesystem;

namespace gaitscope::atlastest {

fs::path makeScratchFolder(const std::string& label) {
  const fs::path root = fs::path(GAITSCOPE_BINARY_DIR) / "test-output" / "atlas";
  fs::create_directories(root);
  std::string pattern = (root / (label + "-XXXXXX")).string();
  EXPECT_NE(::mkdtemp(pattern.data()), nullptr);
  return pattern;
}

std::string mpirunCommand(int processes) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
         "OMPI_MCA_rmaps_base_oversubscribe=1 "
         "mpirun -np " +
         std::to_string(processes) + " --oversubscribe";
}

CommandResult runShell(const std::string& command) {
  const fs::path scratch = makeScratchFolder("run");
  CommandResult result = gaitscope::testing::runCaptured(command, scratch);
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  return result;
}

vtkSmartPointer<vtkImageData> readImage(const fs::path& path) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (path.extension() == ".pvti") {
    vtkNew<vtkXMLPImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0) << path;
    image->DeepCopy(reader->GetOutput());
  } else {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0) << path;
    image->DeepCopy(reader->GetOutput());
  }
  return image;
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto at = std::find(columns.begin(), columns.end(), name);
  EXPECT_NE(at, columns.end()) << "no CSV column " << name;
  return at == columns.end() ? 0 : static_cast<std::size_t>(at - columns.begin());
}

CsvTable parseCsv(const std::string& text) {
  CsvTable table;
  std::vector<std::string> row(1);
  bool quoted = false, first = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        row.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        row.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.emplace_back();
    } else if (c == '\n') {
      (first ? table.columns : table.rows.emplace_back()) = row;
      first = false;
      row.assign(1, "");
    } else {
      row.back() += c;
    }
  }
  EXPECT_TRUE(row.size() == 1 && row[0].empty()) << "the CSV does not end with a line end";
  return table;
}

} // namespace gaitscope::atlastest
