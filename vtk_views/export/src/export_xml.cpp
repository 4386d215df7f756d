#include "export_xml.h"

#include <string>

#include <vtkCommand.h>
#include <vtkErrorCode.h>
#include <vtkImageData.h>
#include <vtkPolyData.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include "export_text.h"
#include "gaitscope_export/export.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::views::exporting {

/// Keeps the last error VTK reported instead of printing it (an observed ErrorEvent is not
/// sent to vtkOutputWindow), so the export can report one clear message.
class XmlDatasetWriter::ErrorCollector : public vtkCommand {
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* callData) override {
    // VTK's text is "ERROR: In file, line N\nClass (0x…): reason\n\n": keep the reason.
    std::string text = callData != nullptr ? static_cast<const char*>(callData) : "";
    if (const auto colon = text.find("): "); colon != std::string::npos) {
      text.erase(0, colon + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) {
      text.pop_back();
    }
    message = text.empty() ? "unknown VTK error" : text;
  }
  std::string message;
};

XmlDatasetWriter::XmlDatasetWriter(bool ascii)
    : ascii_(ascii), errors_(vtkSmartPointer<ErrorCollector>::New()),
      polyDataWriter_(vtkSmartPointer<vtkXMLPolyDataWriter>::New()),
      imageDataWriter_(vtkSmartPointer<vtkXMLImageDataWriter>::New()) {
  configure(polyDataWriter_);
  configure(imageDataWriter_);
}

XmlDatasetWriter::~XmlDatasetWriter() = default;

void XmlDatasetWriter::configure(vtkXMLWriter* writer) {
  if (ascii_) {
    writer->SetDataModeToAscii();
    writer->SetCompressorTypeToNone();
  } else {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff(); // raw bytes: smaller and faster than base64
    writer->SetCompressorTypeToZLib();
  }
  writer->WriteToOutputStringOn();
  writer->AddObserver(vtkCommand::ErrorEvent, errors_);
  writer->AddObserver(vtkCommand::WarningEvent, errors_);
}

void XmlDatasetWriter::write(vtkPolyData* data, const std::filesystem::path& path) {
  polyDataWriter_->SetInputData(data);
  run(polyDataWriter_, path);
}

void XmlDatasetWriter::write(vtkImageData* data, const std::filesystem::path& path) {
  imageDataWriter_->SetInputData(data);
  run(imageDataWriter_, path);
}

void XmlDatasetWriter::run(vtkXMLWriter* writer, const std::filesystem::path& path) {
  errors_->message.clear();
  int written = 0;
  // Serial on purpose: the arrays are tiny, and the TBB backend's thread hand-offs for the
  // per-array ranges cost more than the work (measured: most of the export's time).
  written = writer->Write();
  const unsigned long code = writer->GetErrorCode();
  if (written == 0 || code != vtkErrorCode::NoError) {
    std::string reason = code != vtkErrorCode::NoError ? vtkErrorCode::GetStringFromErrorCode(code)
                                                       : std::string("write failed");
    if (!errors_->message.empty()) {
      reason += " (" + errors_->message + ")";
    }
    throw ExportWriteError("cannot write " + path.string() + ": " + reason);
  }
  // The writer fills an in-memory string (it seeks back to patch offsets, which costs
  // hundreds of small writes per file); one checked write puts it on disk.
  CheckedFile file(path);
  file.write(writer->GetOutputString());
  file.close();
}

} // namespace gaitscope::views::exporting
