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
  const std::string source = "--atlas '" + folder.string() + "'";
  std::error_code error;
  const fs::file_status status = fs::status(folder, error);
  if (fs::is_regular_file(status))
    throw AtlasUsageError(
        source +
        ": is a file, not an atlas folder (give the folder that "
        "gaitscope atlas ... --out DIR made" +
        (folder.filename() == "atlas.vti" || folder.filename() == "atlas.pvti"
             ? ": " + (folder.has_parent_path() ? folder.parent_path().string() : std::string("."))
             : std::string()) +
        ")");
  if (fs::exists(status) && !fs::is_directory(status))
    throw AtlasUsageError(source + ": is not a folder (an atlas is the folder that gaitscope "
                                   "atlas ... --out DIR made)");
  if (!fs::is_directory(status))
    throw AtlasUsageError(source + ": no such folder (make one with gaitscope atlas ... --out " +
                          folder.string() + ")");
  const fs::path file = folder / "atlas.vti";
  if (!fs::is_regular_file(file, error))
    throw AtlasUsageError(source + ": has no atlas.vti; it is not a gaitscope atlas folder");
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(file.c_str()))
    throw AtlasUsageError(source + ": atlas.vti is not a readable VTK image file");
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput())
    throw AtlasUsageError(source + ": atlas.vti cannot be read");
  try {
    return atlas_detail::atlasFromImage(reader->GetOutput(), source);
  } catch (const AtlasUsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw AtlasUsageError(source + ": not a gaitscope atlas: " + e.what());
  }
}

} // namespace gaitscope::views
