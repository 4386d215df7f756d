#pragma once
// VTK XML writers configured for an export (zlib-compressed raw appended binary, or ASCII),
// reused for every file, with VTK's error messages turned into ExportWriteError.

#include <filesystem>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkCommand;
class vtkImageData;
class vtkPolyData;
class vtkXMLImageDataWriter;
class vtkXMLPolyDataWriter;
class vtkXMLWriter;

namespace gaitscope::views::exporting {

class XmlDatasetWriter {
public:
  explicit XmlDatasetWriter(bool ascii);
  ~XmlDatasetWriter();
  XmlDatasetWriter(const XmlDatasetWriter&) = delete;
  XmlDatasetWriter& operator=(const XmlDatasetWriter&) = delete;

  /// Writes `data` to `path` (.vtp); throws ExportWriteError with VTK's reason on failure.
  void write(vtkPolyData* data, const std::filesystem::path& path);
  /// Writes `data` to `path` (.vti).
  void write(vtkImageData* data, const std::filesystem::path& path);

private:
  class ErrorCollector;
  void configure(vtkXMLWriter* writer);
  void run(vtkXMLWriter* writer, const std::filesystem::path& path);

  bool ascii_;
  vtkSmartPointer<ErrorCollector> errors_;
  vtkSmartPointer<vtkXMLPolyDataWriter> polyDataWriter_;
  vtkSmartPointer<vtkXMLImageDataWriter> imageDataWriter_;
};

} // namespace gaitscope::views::exporting
