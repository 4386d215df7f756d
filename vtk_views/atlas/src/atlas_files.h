#pragma once
// The files of an atlas folder: atlas.csv, atlas.vti, atlas.pvti with its pieces (one per
// process), README.txt and open_in_paraview.py. Each write is checked and throws
// OutputWriteError naming the file.

#include <filesystem>
#include <string>

#include "atlas_compute.h"
#include "gaitscope/analysis/check.h"

class vtkImageData;
class vtkMultiProcessController;

namespace gaitscope::views::atlas_detail {

/// Writes `text` to `path` (a file inside the staging folder), checked.
void writeAtlasText(const std::filesystem::path& path, const std::string& text);

/// atlas.csv of the complete atlas (`whole` covers every cell, in cell order).
void writeAtlasCsv(const std::filesystem::path& path, const sweep::AtlasGrid& grid,
                   const AtlasPiece& whole);

/// A complete .vti (zlib-compressed appended binary).
void writeAtlasImage(const std::filesystem::path& path, vtkImageData* image);

/// Collective over `controller`'s ranks (or this process alone when null): each writes its
/// piece `piece` of `pieces` (its own image, possibly empty) as `<stem>/<stem>_<piece>.vti`
/// beside `path`, and rank 0 writes the summary `path` (.pvti) listing them. Returns false
/// when this rank's piece or the summary could not be written.
bool writeAtlasPieces(const std::filesystem::path& path, vtkImageData* image, const Extent& whole,
                      vtkMultiProcessController* controller, int piece, int pieces);

/// README.txt: the files, the grid, the base configuration, what check was given (the
/// normative reference), units and conventions.
void writeAtlasReadme(const std::filesystem::path& path, const sweep::AtlasGrid& grid,
                      const AtlasPiece& whole, const analysis::CheckOptions& check);
/// open_in_paraview.py for this atlas's keys, values, units and metrics with their colour
/// scales over `whole` (every cell, in cell order) (atlas_script.cpp).
void writeAtlasParaViewScript(const std::filesystem::path& path, const sweep::AtlasGrid& grid,
                              const AtlasPiece& whole);

} // namespace gaitscope::views::atlas_detail
