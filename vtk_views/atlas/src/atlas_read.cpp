// gaitscope::views::readAtlas: an atlas folder back into memory (from its atlas.vti).
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataReader.h>

#include "atlas_dataset.h"
#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace fs = std::filesystem;

namespace gaitscope::views {

AtlasTable readAtlas(const fs::path& folder) {
  const std::string source = " '" + folder.string() + "'"; // follows the input's name
  const auto fail = [&](const std::string& problem) {
    return AtlasUsageError(AtlasUsageError::Input::Folder, source + ": " + problem);
  };
  std::error_code error;
  // Flag-free: a front end names the input and adds its own remedy (app/atlas_input.cpp).
  const fs::file_status status = fs::status(folder, error);
  if (fs::is_regular_file(status))
    throw fail("is a file, not an atlas folder");
  if (fs::exists(status) && !fs::is_directory(status))
    throw fail("is not a folder");
  if (!fs::is_directory(status))
    throw fail("no such folder");
  const fs::path file = folder / "atlas.vti";
  if (!fs::is_regular_file(file, error))
    throw fail("has no atlas.vti; it is not a gaitscope atlas folder");
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(file.c_str()))
    throw fail("atlas.vti is not a readable VTK image file");
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput())
    throw fail("atlas.vti cannot be read");
  try {
    return atlas_detail::atlasFromImage(reader->GetOutput(), source);
  } catch (const AtlasUsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw fail(std::string("not a gaitscope atlas: ") + e.what());
  }
}

} // namespace gaitscope::views
