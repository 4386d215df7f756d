#include "atlas_files.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <vtkImageData.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkTrivialProducer.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPImageDataWriter.h>

#include "gaitscope/io/output_target.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace fs = std::filesystem;

namespace gaitscope::views::atlas_detail {
namespace {

constexpr std::size_t kCsvChunk = 1 << 20; // bytes buffered between writes
// zlib level 1 (VTK's default is 5): writing the files is the serial part of a run, and
// level 1 cuts zlib's time by a third (perf, 10^4 cells) for files 8 % larger.
constexpr int kCompressionLevel = 1;

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

[[noreturn]] void writeFailed(const fs::path& path, int error) {
  throw OutputWriteError("cannot write " + path.string() + ": " +
                         (error ? std::strerror(error) : "write error"));
}

} // namespace

void writeAtlasCsv(const fs::path& path, const AtlasGrid& grid, const AtlasPiece& whole) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file)
    writeFailed(path, errno);
  const auto flush = [&](std::string& text) {
    if (!text.empty() && std::fwrite(text.data(), 1, text.size(), file.get()) != text.size())
      writeFailed(path, errno);
    text.clear();
  };
  std::string text = atlasCsvHeader(grid) + "\n";
  const std::size_t columns = atlasValueColumns().size();
  for (std::int64_t cell = 0; cell < grid.cellCount(); ++cell) {
    const auto at = static_cast<std::size_t>(cell);
    appendAtlasCsvRow(text, grid, cell,
                      std::span<const double>(whole.values).subspan(at * columns, columns),
                      whole.texts[at]);
    if (text.size() > kCsvChunk)
      flush(text);
  }
  flush(text);
  if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
    writeFailed(path, errno);
  if (std::fclose(file.release()) != 0)
    writeFailed(path, errno);
}

void writeAtlasImage(const fs::path& path, vtkImageData* image) {
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff(); // raw binary
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(kCompressionLevel);
  if (writer->Write() != 1 || writer->GetErrorCode() != 0)
    writeFailed(path, 0);
}

bool writeAtlasPieces(const fs::path& path, vtkImageData* image, const Extent& whole,
                      vtkMultiProcessController* controller, int piece, int pieces) {
  // The summary needs the whole extent, which an image holding one piece does not know.
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(image);
  int wholeExtent[6];
  std::copy(whole.begin(), whole.end(), wholeExtent);
  producer->SetWholeExtent(wholeExtent);
  vtkNew<vtkXMLPImageDataWriter> writer;
  writer->SetInputConnection(producer->GetOutputPort());
  writer->SetController(controller);
  writer->SetFileName(path.c_str());
  writer->SetNumberOfPieces(pieces);
  writer->SetStartPiece(piece);
  writer->SetEndPiece(piece);
  writer->SetUseSubdirectory(true);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(kCompressionLevel);
  return writer->Write() == 1 && writer->GetErrorCode() == 0;
}

} // namespace gaitscope::views::atlas_detail
