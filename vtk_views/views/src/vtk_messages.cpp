#include "gaitscope_views/vtk_messages.h"

#include <cstdio>

#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

namespace gaitscope::views {
namespace {

thread_local VtkMessageCapture* currentCapture = nullptr;

/// Prints every message as one gaitscope line on standard error, or hands it to the
/// thread's capture.
class GaitscopeOutputWindow : public vtkOutputWindow {
public:
  static GaitscopeOutputWindow* New();
  vtkTypeMacro(GaitscopeOutputWindow, vtkOutputWindow)

      void DisplayText(const char* text) override {
    const std::string line = vtkMessageLine(text != nullptr ? text : "");
    if (line.empty())
      return;
    const MessageTypes type = GetCurrentMessageType();
    const bool error = type == MESSAGE_TYPE_ERROR;
    const bool warning = type == MESSAGE_TYPE_WARNING || type == MESSAGE_TYPE_GENERIC_WARNING;
    if ((error || warning) && currentCapture != nullptr) {
      currentCapture->collect(error, line);
      return;
    }
    const char* kind = error ? "VTK error: " : warning ? "VTK warning: " : "VTK: ";
    std::fprintf(stderr, "gaitscope: %s%s\n", kind, line.c_str());
    std::fflush(stderr);
  }

protected:
  GaitscopeOutputWindow() = default;
};
vtkStandardNewMacro(GaitscopeOutputWindow);

} // namespace

std::string vtkMessageLine(const std::string& message) {
  std::string text = message;
  // "ERROR: In <file>, line <n>\n", "Warning: In ...", "Generic Warning: In ...".
  if (const auto in = text.find(": In "); in != std::string::npos && in < 20) {
    const auto end = text.find('\n', in);
    text.erase(0, end == std::string::npos ? text.size() : end + 1);
  }
  // "vtkPNGWriter (0x55d0c1a2b3c0): " before the text.
  if (const auto open = text.find(" (0x"); open != std::string::npos) {
    const auto close = text.find("): ", open);
    if (close != std::string::npos && text.find('\n') > close && text.find(' ') == open)
      text.erase(0, close + 3);
  }
  std::string line;
  for (char c : text) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space) {
      if (!line.empty() && line.back() != ' ')
        line += ' ';
    } else {
      line += c;
    }
  }
  while (!line.empty() && line.back() == ' ')
    line.pop_back();
  return line;
}

void routeVtkMessages() {
  static bool routed = false;
  if (routed)
    return;
  routed = true;
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<GaitscopeOutputWindow> window;
  vtkOutputWindow::SetInstance(window);
}

VtkMessageCapture::VtkMessageCapture() : outer_(currentCapture) {
  currentCapture = this;
}

VtkMessageCapture::~VtkMessageCapture() {
  currentCapture = outer_;
}

std::string VtkMessageCapture::last() const {
  return error_.empty() ? warning_ : error_;
}

void VtkMessageCapture::collect(bool error, const std::string& line) {
  (error ? error_ : warning_) = line;
}

} // namespace gaitscope::views
