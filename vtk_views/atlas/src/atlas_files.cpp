// atlas.pvd: the collection of 3-D blocks of a 4- to 6-key atlas (atlas_files.h).
#include "atlas_files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "atlas_dataset.h"
#include "gaitscope/io/output_target.h"

using namespace gaitscope::sweep;

namespace fs = std::filesystem;

namespace gaitscope::views::atlas_detail {

std::string atlasBlockFile(const AtlasGrid& grid, std::int64_t block) {
  const auto outer = blockIndices(grid, block);
  std::string name = "blocks/atlas";
  for (std::size_t a = kMaxImageAxes; a < grid.axes().size(); ++a)
    name.append("_").append(std::to_string(outer[a - kMaxImageAxes]));
  return name.append(".vti");
}

void writeAtlasCollection(const fs::path& path, const AtlasGrid& grid) {
  // ParaView's PVD reader: data sets of one timestep form one multiblock, one block per part.
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                     "byte_order=\"LittleEndian\">\n  <Collection>\n";
  const auto d = grid.dimensions();
  for (std::int64_t block = 0; block < blockCount(grid); ++block) {
    const auto outer = blockIndices(grid, block);
    const std::int64_t part = outer[1] + std::int64_t(d[4]) * outer[2];
    text += "    <DataSet timestep=\"" + formatAtlasNumber(grid.value(kMaxImageAxes, outer[0])) +
            "\" group=\"\" part=\"" + std::to_string(part) + "\" file=\"" +
            atlasBlockFile(grid, block) + "\"/>\n";
  }
  text += "  </Collection>\n</VTKFile>\n";
  struct Closer {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  std::unique_ptr<std::FILE, Closer> file(std::fopen(path.c_str(), "wb"));
  const auto failed = [&](int error) {
    throw io::OutputWriteError("cannot write " + path.string() + ": " +
                               (error ? std::strerror(error) : "write error"));
  };
  if (!file)
    failed(errno);
  if (std::fwrite(text.data(), 1, text.size(), file.get()) != text.size())
    failed(errno);
  if (std::fclose(file.release()) != 0)
    failed(errno);
}

} // namespace gaitscope::views::atlas_detail
