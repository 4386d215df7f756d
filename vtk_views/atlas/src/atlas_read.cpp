// gaitscope::views::readAtlas: an atlas folder back into memory (from its atlas.vti, or
// from the blocks its atlas.pvd lists).
#include <fstream>
#include <regex>
#include <sstream>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkXMLImageDataReader.h>

#include "atlas_dataset.h"
#include "gaitscope_atlas/atlas.h"

using namespace gaitscope::sweep;

namespace fs = std::filesystem;

namespace gaitscope::views {
namespace {

/// An error in the atlas folder: `source` (" 'folder'") follows the input's name.
AtlasUsageError folderError(const std::string& source, const std::string& problem) {
  return AtlasUsageError(AtlasUsageError::Input::Folder, source + ": " + problem);
}

void readImage(const fs::path& file, const std::string& source, const std::string& name,
               std::optional<AtlasTable>& table) {
  vtkNew<vtkXMLImageDataReader> reader;
  if (!reader->CanReadFile(file.c_str()))
    throw folderError(source, name + " is not a readable VTK image file");
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetErrorCode() != 0 || !reader->GetOutput())
    throw folderError(source, name + " cannot be read");
  try {
    atlas_detail::atlasFromImage(reader->GetOutput(), source, table);
  } catch (const AtlasUsageError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw folderError(source, std::string("not a gaitscope atlas: ") + e.what());
  }
}

} // namespace

AtlasTable readAtlas(const fs::path& folder) {
  const std::string source = " '" + folder.string() + "'"; // follows the input's name
  std::error_code error;
  // Flag-free: a front end names the input and adds its own remedy (app/atlas_input.cpp).
  const fs::file_status status = fs::status(folder, error);
  if (fs::is_regular_file(status))
    throw folderError(source, "is a file, not an atlas folder");
  if (fs::exists(status) && !fs::is_directory(status))
    throw folderError(source, "is not a folder");
  if (!fs::is_directory(status))
    throw folderError(source, "no such folder");
  std::optional<AtlasTable> table;
  if (fs::is_regular_file(folder / "atlas.vti", error)) {
    readImage(folder / "atlas.vti", source, "atlas.vti", table);
    return std::move(*table);
  }
  const fs::path collection = folder / "atlas.pvd";
  if (!fs::is_regular_file(collection, error))
    throw folderError(source, "has no atlas.vti nor atlas.pvd; it is not a gaitscope atlas folder");
  std::ifstream in(collection);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  static const std::regex file(R"re(file="([^"]+)")re");
  std::int64_t blocks = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), file); it != std::sregex_iterator();
       ++it, ++blocks) {
    const std::string name = (*it)[1].str();
    if (name.find("..") != std::string::npos || name.starts_with("/"))
      throw folderError(source, "atlas.pvd names a file outside the folder: " + name);
    readImage(folder / name, source, name, table);
  }
  if (!table || blocks != atlas_detail::blockCount(table->grid))
    throw folderError(source,
                      "atlas.pvd lists " + std::to_string(blocks) + " blocks; the atlas has " +
                          std::to_string(table ? atlas_detail::blockCount(table->grid) : 0));
  return std::move(*table);
}

} // namespace gaitscope::views
