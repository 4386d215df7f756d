#include "gaitscope_views/offscreen.h"

#include <dlfcn.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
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
#include "gaitscope_views/atlas_view.h"
#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/vtk_messages.h"
#include "gaitscope_views/workspace_view.h"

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
  std::unique_ptr<Dashboard> dashboard;
  std::unique_ptr<SkeletonView> skeleton;
  std::unique_ptr<GaitChart> chart;
  std::unique_ptr<NormativeChart> normative;
  std::unique_ptr<DetJFieldView> detJ;
  std::unique_ptr<WorkspaceView> workspace;
  std::unique_ptr<AtlasView> atlas;

  void openWindow(int width, int height);
};

void OffscreenScene::Impl::openWindow(int width, int height) {
  std::string why;
  if (!displayAvailable(&why)) // VTK would abort the process
    throw std::runtime_error("offscreen rendering needs an X display (" + why + ")");
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // deterministic pixels (Linux default is 8 samples)
  window->SetSize(width, height);
  window->SetWindowName("gaitscope");
}

OffscreenScene::OffscreenScene(ViewKind kind, std::span<const FrameData> frames,
                               const GaitModel& model, int width, int height,
                               const SceneOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.kind = kind;
  if (kind == ViewKind::Atlas)
    throw std::invalid_argument("the atlas view shows an atlas, not a walk");
  s.openWindow(width, height);
  vtkRenderer* single = nullptr;
  switch (kind) {
  case ViewKind::Dashboard:
    s.dashboard = std::make_unique<Dashboard>(frames, model, options.normative);
    s.dashboard->addToWindow(s.window);
    break;
  case ViewKind::Skeleton:
    s.skeleton = std::make_unique<SkeletonView>(frames, model);
    single = s.skeleton->renderer();
    break;
  case ViewKind::Chart:
    if (options.normative) {
      s.normative = std::make_unique<NormativeChart>(frames, *options.normative);
      single = s.normative->renderer();
    } else {
      s.chart = std::make_unique<GaitChart>(frames, model);
      single = s.chart->renderer();
    }
    break;
  case ViewKind::DetJ:
    s.detJ = std::make_unique<DetJFieldView>(frames, model);
    single = s.detJ->renderer();
    break;
  case ViewKind::Workspace:
    s.workspace = std::make_unique<WorkspaceView>(frames, model);
    single = s.workspace->renderer();
    break;
  case ViewKind::Atlas:
    break;
  }
  if (single) {
    single->SetViewport(0.0, 0.0, 1.0, 1.0);
    s.window->AddRenderer(single);
  }
}

OffscreenScene::OffscreenScene(const AtlasTable& atlas, std::string_view metric, AtlasSlice slice,
                               int width, int height)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.kind = ViewKind::Atlas;
  s.atlas = std::make_unique<AtlasView>(atlas, metric, slice); // an unknown metric: no window
  s.openWindow(width, height);
  s.atlas->renderer()->SetViewport(0.0, 0.0, 1.0, 1.0);
  s.window->AddRenderer(s.atlas->renderer());
}

OffscreenScene::~OffscreenScene() = default;

ViewKind OffscreenScene::kind() const {
  return impl_->kind;
}

void OffscreenScene::setFrame(int index) {
  Impl& s = *impl_;
  if (s.dashboard)
    s.dashboard->setFrame(index);
  if (s.skeleton)
    s.skeleton->setFrame(index);
  if (s.chart)
    s.chart->setFrame(index);
  if (s.normative)
    s.normative->setFrame(index);
  if (s.detJ)
    s.detJ->setFrame(index);
  if (s.workspace)
    s.workspace->setFrame(index);
}

void OffscreenScene::setDisplayMode(DisplayMode mode) {
  if (impl_->dashboard)
    impl_->dashboard->setDisplayMode(mode);
  if (impl_->skeleton)
    impl_->skeleton->setDisplayMode(mode);
}

void OffscreenScene::setSingularThreshold(double threshold) {
  Impl& s = *impl_;
  if (s.dashboard)
    s.dashboard->setSingularThreshold(threshold);
  if (s.skeleton)
    s.skeleton->setSingularThreshold(threshold);
  if (s.chart)
    s.chart->setSingularThreshold(threshold);
  if (s.detJ)
    s.detJ->setSingularThreshold(threshold);
  if (s.workspace)
    s.workspace->setSingularThreshold(threshold);
}

void OffscreenScene::setWalkFrameCount(int frames) {
  if (impl_->dashboard)
    impl_->dashboard->setWalkFrameCount(frames);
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
Dashboard* OffscreenScene::dashboard() const {
  return impl_->dashboard.get();
}
SkeletonView* OffscreenScene::skeleton() const {
  return impl_->dashboard ? &impl_->dashboard->skeleton() : impl_->skeleton.get();
}
GaitChart* OffscreenScene::chart() const {
  return impl_->dashboard ? &impl_->dashboard->chart() : impl_->chart.get();
}
NormativeChart* OffscreenScene::normativeChart() const {
  return impl_->dashboard ? impl_->dashboard->normativeChart() : impl_->normative.get();
}
DetJFieldView* OffscreenScene::detJField() const {
  return impl_->dashboard ? &impl_->dashboard->detJField() : impl_->detJ.get();
}
WorkspaceView* OffscreenScene::workspace() const {
  return impl_->dashboard ? &impl_->dashboard->workspace() : impl_->workspace.get();
}
AtlasView* OffscreenScene::atlasView() const {
  return impl_->atlas.get();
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
