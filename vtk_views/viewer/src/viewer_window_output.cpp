
#include <cmath>
#include <iostream>
#include <stdexcept>

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkImageData.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/workspace_view.h"
#include "viewer_picking.h"
#include "viewer_window_impl.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views {

namespace fs = std::filesystem;

vtkCamera* ViewerWindow::Impl::skeletonCamera() const {
  return dashboard->skeleton().renderer()->GetActiveCamera();
}

void ViewerWindow::Impl::showInspector() {
  // Fitted into the strip's right part (long problem texts of an atlas cell stay inside).
  const int* size = controls.strip->GetSize();
  controls.inspector->SetInput(
      detail::fitInspector(controls.inspector, forDisplay(state.inspectorText()), size[0], size[1])
          .c_str());
}

void ViewerWindow::Impl::report(const std::string& message) const {
  if (options.report)
    options.report(message);
  else
    std::cerr << "gaitscope: " << message << "\n" << std::flush;
}

vtkSmartPointer<vtkImageData> ViewerWindow::Impl::capture() {
  sync();
  return captureWindow(window);
}

fs::path ViewerWindow::Impl::saveScreenshot() {
  const std::string name = "gaitscope-" + std::to_string(state.currentFrame().frame) + ".png";
  const fs::path target = fs::absolute(options.screenshotFolder / name);
  writePngImage(capture(), target); // replaced only by a complete file (output_target.h)
  return target;
}

vtkSmartPointer<vtkImageData> ViewerWindow::capture() {
  return impl_->capture();
}

fs::path ViewerWindow::saveScreenshot() {
  return impl_->saveScreenshot();
}

vtkRenderWindow* ViewerWindow::window() const {
  return impl_->window;
}
vtkRenderWindowInteractor* ViewerWindow::interactor() const {
  return impl_->interactor;
}
Dashboard& ViewerWindow::dashboard() const {
  return *impl_->dashboard;
}
AtlasView* ViewerWindow::atlasPanel() const {
  return impl_->atlasPanel.get();
}
double ViewerWindow::skeletonZoom() const {
  return impl_->skeletonCamera()->GetParallelScale();
}
double ViewerWindow::skeletonCameraX() const {
  return impl_->skeletonCamera()->GetFocalPoint()[0];
}

namespace {
std::array<int, 2> rounded(const std::array<double, 3>& d) {
  return {static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1]))};
}

ViewerWindow::ScreenBox rendererBox(vtkRenderer* renderer) {
  const int* origin = renderer->GetOrigin();
  const int* size = renderer->GetSize();
  return {static_cast<double>(origin[0]), static_cast<double>(origin[0] + size[0]),
          static_cast<double>(origin[1]), static_cast<double>(origin[1] + size[1])};
}

/// A text actor's box on the screen (vtkTextActor::GetBoundingBox is relative to its anchor).
ViewerWindow::ScreenBox textBox(vtkTextActor* text, vtkRenderer* renderer) {
  double box[4];
  text->GetBoundingBox(renderer, box);
  const double* anchor = text->GetPositionCoordinate()->GetComputedDoubleViewportValue(renderer);
  const int* origin = renderer->GetOrigin();
  return {origin[0] + anchor[0] + box[0], origin[0] + anchor[0] + box[1] + 1,
          origin[1] + anchor[1] + box[2], origin[1] + anchor[1] + box[3] + 1};
}
} // namespace

ViewerWindow::ScreenBox ViewerWindow::helpPanelBox() const {
  return rendererBox(impl_->controls.helpPanel);
}
ViewerWindow::ScreenBox ViewerWindow::helpTextBox() const {
  return textBox(impl_->controls.help, impl_->controls.helpPanel);
}
ViewerWindow::ScreenBox ViewerWindow::inspectorTextBox() const {
  return textBox(impl_->controls.inspector, impl_->controls.strip);
}
ViewerWindow::ScreenBox ViewerWindow::inspectorArea() const {
  ScreenBox strip = rendererBox(impl_->controls.strip);
  strip.x0 += detail::kInspectorLeft * (strip.x1 - strip.x0);
  return strip;
}

std::array<int, 2> ViewerWindow::displayPositionOf(Joint joint) const {
  const glm::dvec3& p = impl_->state.currentFrame().joint(joint);
  return rounded(detail::worldToDisplay(impl_->dashboard->skeleton().renderer(), p.x, p.y, p.z));
}
std::array<int, 2> ViewerWindow::displayPositionOfDetJ(double thetaDeg, double zetaDeg) const {
  return rounded(
      detail::worldToDisplay(impl_->dashboard->detJField().renderer(), thetaDeg, zetaDeg, 0.0));
}
std::array<int, 2> ViewerWindow::displayPositionOfWorkspace(double forward, double up) const {
  return rounded(
      detail::worldToDisplay(impl_->dashboard->workspace().renderer(), forward, up, 0.0));
}
std::array<int, 2> ViewerWindow::displayPositionOfChartPercent(double percent) const {
  const GaitChart* chart = impl_->dashboard->chart();
  if (!chart)
    throw std::logic_error("the chart is in its normative mode: it is not a timeline");
  const auto area = detail::chartPlotArea(chart->renderer());
  if (!area)
    throw std::logic_error("the chart is not laid out yet: render() first");
  return {static_cast<int>(std::lround(area->displayXAt(percent))),
          static_cast<int>(std::lround(0.5 * (area->bottom + area->top)))};
}
std::array<int, 2> ViewerWindow::displayPositionOfAtlasCell(std::int64_t cell) const {
  if (!impl_->atlasPanel)
    throw std::logic_error("no atlas panel: attach an atlas to the state first");
  const glm::dvec2 centre = impl_->atlasPanel->cellCentre(cell);
  return rounded(detail::worldToDisplay(impl_->atlasPanel->renderer(), centre.x, centre.y, 0.0));
}
std::array<int, 2> ViewerWindow::timeSliderPosition(double fraction) const {
  return detail::sliderTrackPosition(impl_->controls.timeSlider, impl_->controls.strip, fraction);
}
std::array<int, 2> ViewerWindow::parameterSliderPosition(ViewerParameter which,
                                                         double fraction) const {
  return detail::sliderTrackPosition(
      impl_->controls.parameterSliders[static_cast<std::size_t>(which)], impl_->controls.strip,
      fraction);
}
std::string ViewerWindow::statusText() const {
  const char* text = impl_->controls.status->GetInput();
  return text ? text : "";
}
std::string ViewerWindow::inspectorText() const {
  const char* text = impl_->controls.inspector->GetInput();
  return text ? text : "";
}
std::string ViewerWindow::bannerText() const {
  return impl_->bannerShown ? impl_->bannerMessage : std::string();
}
bool ViewerWindow::helpShown() const {
  return impl_->controls.help->GetVisibility() != 0;
}

} // namespace gaitscope::views
