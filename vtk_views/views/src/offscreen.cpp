#include "gaitscope_views/offscreen.h"

#include <dlfcn.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include <vtkAutoInit.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include "gaitscope/io/output_target.h"
#include "gaitscope_views/vtk_messages.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

// The object factories that make vtkRenderWindow an OpenGL window and give text, charts
// and interactors their implementations, registered by the library itself so any program
// using OffscreenScene works without its own vtk_module_autoinit (the counts make a second
// registration from a program's autoinit harmless).
VTK_MODULE_INIT(vtkRenderingOpenGL2);
VTK_MODULE_INIT(vtkRenderingFreeType);
VTK_MODULE_INIT(vtkRenderingContextOpenGL2);
VTK_MODULE_INIT(vtkInteractionStyle);

namespace gaitscope::views {

bool displayAvailable(std::string* reason) {
  auto fail = [&](const std::string& why) {
    if (reason)
      *reason = why;
    return false;
  };
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    return fail("DISPLAY is not set");
  // The probe connection stays open for the life of the process: Xvfb resets when its last
  // client disconnects, and a window opened during that reset fails ("bad X server
  // connection"), which VTK turns into an abort. One idle connection prevents that between
  // successive windows (tests, --frames). libX11 is loaded at run time so the library needs
  // no X11 link line of its own.
  static void* connection = nullptr;
  static std::string connectedTo;
  if (connection && connectedTo == display)
    return true;
  void* x11 = dlopen("libX11.so.6", RTLD_NOW | RTLD_LOCAL);
  if (!x11)
    return fail("libX11.so.6 cannot be loaded");
  using OpenDisplay = void* (*)(const char*);
  auto open = reinterpret_cast<OpenDisplay>(dlsym(x11, "XOpenDisplay"));
  if (!open)
    return fail("libX11.so.6 has no XOpenDisplay");
  // A server that is resetting (its previous last client just left, e.g. the previous test
  // process) refuses connections for a moment: retry for up to ~2 s before giving up.
  for (int attempt = 0; attempt < 40 && !connection; ++attempt) {
    connection = open(display);
    if (!connection)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!connection)
    return fail(std::string("cannot open X display '") + display + "'");
  connectedTo = display;
  return true;
}

struct OffscreenScene::Impl {
  ViewKind kind = ViewKind::Dashboard;
  vtkNew<vtkRenderWindow> window;
  std::unique_ptr<View> view;
};

OffscreenScene::OffscreenScene(ViewKind kind, const ViewSource& source, int width, int height)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.kind = kind;
  s.view = makeView(kind, source); // a bad source or an unknown atlas metric: no window
  std::string why;
  if (!displayAvailable(&why)) // VTK would abort the process
    throw std::runtime_error("offscreen rendering needs an X display (" + why + ")");
  s.window->SetOffScreenRendering(1);
  s.window->SetMultiSamples(0); // deterministic pixels (Linux default is 8 samples)
  s.window->SetSize(width, height);
  s.window->SetWindowName("gaitscope");
  s.view->addToWindow(s.window);
}

OffscreenScene::OffscreenScene(ViewKind kind, std::span<const FrameData> frames,
                               const GaitModel& model, int width, int height,
                               const SceneOptions& options)
    : OffscreenScene(kind,
                     ViewSource{.frames = frames, .model = &model, .normative = options.normative},
                     width, height) {}

OffscreenScene::OffscreenScene(const AtlasTable& atlas, std::string_view metric, AtlasSlice slice,
                               int width, int height)
    : OffscreenScene(ViewKind::Atlas,
                     ViewSource{.atlas = &atlas, .atlasMetric = metric, .atlasSlice = slice}, width,
                     height) {}

OffscreenScene::~OffscreenScene() = default;

ViewKind OffscreenScene::kind() const {
  return impl_->kind;
}

View& OffscreenScene::view() const {
  return *impl_->view;
}

void OffscreenScene::setFrame(int index) {
  impl_->view->setFrame(index);
}

void OffscreenScene::setDisplayMode(DisplayMode mode) {
  impl_->view->setDisplayMode(mode);
}

void OffscreenScene::setSingularThreshold(double threshold) {
  impl_->view->setSingularThreshold(threshold);
}

void OffscreenScene::setWalkFrameCount(int frames) {
  impl_->view->setWalkFrameCount(frames);
}

vtkSmartPointer<vtkImageData> captureWindow(vtkRenderWindow* window) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff(); // front-buffer reads under Mesa llvmpipe can come back black
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

vtkSmartPointer<vtkImageData> OffscreenScene::capture() {
  return captureWindow(impl_->window);
}

void OffscreenScene::writePng(const std::filesystem::path& path) {
  writePngImage(capture(), path);
}

vtkRenderWindow* OffscreenScene::window() const {
  return impl_->window;
}

std::string encodePng(vtkImageData* image) {
  VtkMessageCapture messages;
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn(); // written by writeOutputFile, whose writes are all checked
  writer->SetInputData(image);
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (writer->GetErrorCode() != 0 || bytes == nullptr || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("cannot encode the image as PNG" +
                             (messages.last().empty() ? std::string() : ": " + messages.last()));
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     static_cast<std::size_t>(bytes->GetNumberOfValues()));
}

void writePngImage(vtkImageData* image, const std::filesystem::path& path) {
  writeOutputFile(path, encodePng(image));
}

} // namespace gaitscope::views
