#include "gaitscope_viewer/viewer_window.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <vtkAutoInit.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderWidget.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include "gaitscope_views/dashboard.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/workspace_view.h"
#include "viewer_normative.h"
#include "viewer_picking.h"
#include "viewer_window_impl.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

// The X11 interactor (event loop, timers) is an object-factory override in RenderingUI.
VTK_MODULE_INIT(vtkRenderingUI);

namespace gaitscope::views {
namespace {

using Clock = ViewerClock;
namespace fs = std::filesystem;

constexpr int kTimerMilliseconds = 15;   // the animation clock; frames follow dt, not this
constexpr double kMaxTickSeconds = 0.25; // after a stall, do not jump ahead more than this
constexpr double kBannerSeconds = 4.0;   // information messages fade; errors stay
constexpr double kJointPickPixels = 12.0;
constexpr double kWheelZoom = 1.1;
constexpr double kDashboardShare = 0.66; // of the window's width, when an atlas is shown

/// Breaks lines longer than `columns` at spaces, indenting the continuation (the banner
/// must fit the window).
std::string wrapLines(const std::string& text, std::size_t columns) {
  std::string out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string rest = text.substr(start, end - start);
    while (rest.size() > columns) {
      std::size_t cut = rest.rfind(' ', columns);
      if (cut == std::string::npos || cut < 8)
        cut = columns;
      out += rest.substr(0, cut) + "\n    ";
      rest = rest.substr(cut < rest.size() && rest[cut] == ' ' ? cut + 1 : cut);
    }
    out += rest;
    if (end >= text.size())
      return out;
    out += '\n';
    start = end + 1;
  }
}

} // namespace

void ViewerWindow::Impl::rebuildDashboard() {
  if (dashboard)
    dashboard->removeFromWindow(window);
  dashboard.reset(); // its spans point into frames the state has replaced
  realism.reset();
  if (state.normativeChart()) {
    std::string error;
    realism = detail::viewerRealism(state.model(), state.frames(), error);
    if (!realism) {
      state.toggleNormativeChart();
      state.setMessage(error, true);
    }
  }
  dashboard =
      std::make_unique<Dashboard>(state.frames(), state.model(), realism ? &*realism : nullptr);
  builtNormative = state.normativeChart();
  // Above the control strip (and left of the atlas panel).
  dashboard->addToWindow(
      window, {0.0, detail::kControlStripHeight, atlasPanel ? kDashboardShare : 1.0, 1.0});
  defaultZoom = skeletonCamera()->GetParallelScale();
  appliedMode.reset();
  appliedThreshold.reset();
  updateTimeSlider();
  builtRevision = state.walkRevision();
  builtModelRevision = state.modelRevision();
  built = true;
}

void ViewerWindow::Impl::updateTimeSlider() {
  // Frame numbers on the slider: an endless walk's window starts past frame 0.
  const int first = state.firstFrameNumber();
  detail::setSliderRange(controls.timeSlider, first, first + std::max(1, state.frameCount() - 1));
  detail::setSliderTitle(controls.timeSlider, state.timeRangeText());
}

void ViewerWindow::Impl::sync() {
  // The normative chart holds its own analysis of the walk: new frames rebuild it too.
  if (!built || builtModelRevision != state.modelRevision() ||
      builtNormative != state.normativeChart() ||
      (state.normativeChart() && builtRevision != state.walkRevision())) {
    rebuildDashboard(); // a new model or chart: new fields, new views
  } else if (builtRevision != state.walkRevision()) {
    // The same model, other frames (grown, moved, turned): the views take them in place.
    dashboard->setFrames(state.frames());
    updateTimeSlider();
    builtRevision = state.walkRevision();
  }
  if (appliedMode != state.displayMode()) {
    dashboard->setDisplayMode(state.displayMode());
    appliedMode = state.displayMode();
  }
  if (appliedThreshold != state.singularThreshold()) {
    dashboard->setSingularThreshold(state.singularThreshold());
    appliedThreshold = state.singularThreshold();
  }
  dashboard->setFrame(state.frame());
  if (atlasPanel && markedRevision != state.walkRevision()) {
    atlasPanel->setCurrentParameters(state.model().parameters());
    markedRevision = state.walkRevision();
  }

  if (!scrubbing)
    detail::setSliderValue(controls.timeSlider, state.currentFrame().frame);
  const auto& parameters = viewerParameters();
  for (std::size_t i = 0; i < parameters.size(); ++i)
    if (draggedParameter != i) // a rejected value snaps back to the walk's value
      detail::setSliderValue(controls.parameterSliders[i],
                             state.parameter(parameters[i].parameter));

  controls.status->SetInput(forDisplay(state.statusText()).c_str());
  showInspector();
  if (state.message() != bannerMessage) {
    bannerMessage = state.message();
    bannerSince = Clock::now();
    bannerShown = !bannerMessage.empty();
  }
  // DejaVu Sans averages about 0.55 of its size per character.
  const double perCharacter = 0.55 * controls.banner->GetTextProperty()->GetFontSize();
  const auto columns =
      static_cast<std::size_t>(std::max(40.0, window->GetSize()[0] / perCharacter - 4));
  controls.banner->SetInput(forDisplay(wrapLines(bannerMessage, columns)).c_str());
  const auto& red = state.messageIsError() ? std::array{0.75, 0.0, 0.0} : std::array{0.1, 0.1, 0.1};
  controls.banner->GetTextProperty()->SetColor(red[0], red[1], red[2]);
  controls.banner->GetTextProperty()->SetBold(state.messageIsError());
  controls.banner->SetVisibility(bannerShown);
  detail::showHelp(controls, state.helpVisible());
}

void ViewerWindow::Impl::observe(vtkSliderWidget* slider, unsigned long event,
                                 std::function<void()> f) {
  auto command = vtkSmartPointer<detail::FunctionCommand>::New();
  command->function = std::move(f);
  slider->AddObserver(event, command);
  commands.push_back(command);
}

ViewerWindow::ViewerWindow(ViewerState& state, const ViewerOptions& options)
    : impl_(std::make_unique<Impl>(state, options)) {
  Impl& d = *impl_;
  d.window->SetMultiSamples(0); // the same pixels on every machine (tests compare images)
  if (options.offscreen)
    d.window->SetOffScreenRendering(1);
  d.window->SetSize(options.width, options.height);
  d.window->SetWindowName("gaitscope view");
  d.interactor->SetRenderWindow(d.window);
  d.interactor->SetInteractorStyle(d.style);
  d.controls = detail::makeViewerControls(d.window, d.interactor);
  if (const AtlasTable* atlas = state.atlas()) {
    const AtlasSlice slice =
        options.atlasSlice.value_or(AtlasView::sliceOf(*atlas, state.model().parameters()));
    d.atlasPanel = std::make_unique<AtlasView>(*atlas, state.atlasMetric()->name, slice);
    d.atlasPanel->addToWindow(d.window, {kDashboardShare, detail::kControlStripHeight, 1.0, 1.0});
    d.atlasPanel->setCurrentParameters(state.model().parameters());
    d.markedRevision = state.walkRevision();
  }
  d.rebuildDashboard();
  // The inspector's text is fitted again whenever the strip changes size.
  d.inspectorLayout =
      std::make_unique<ResizeHook>(d.controls.strip, [&d](int, int) { d.showInspector(); });

  d.style->handlers.keyPress = [&d] { d.onKey(); };
  d.style->handlers.mouseMove = [&d] {
    const int* p = d.interactor->GetEventPosition();
    if (d.pick(p[0], p[1], d.chartDragging))
      d.window->Render();
  };
  d.style->handlers.leftButtonDown = [&d] {
    const int* p = d.interactor->GetEventPosition();
    d.chartDragging =
        d.dashboard->chart() && d.dashboard->chart()->renderer()->IsInViewport(p[0], p[1]);
    if (d.pick(p[0], p[1], true))
      d.window->Render();
  };
  d.style->handlers.leftButtonUp = [&d] { d.chartDragging = false; };
  d.style->handlers.wheel = [&d](bool forward) {
    const int* p = d.interactor->GetEventPosition();
    if (!d.dashboard->skeleton().renderer()->IsInViewport(p[0], p[1]))
      return;
    vtkCamera* camera = d.skeletonCamera();
    camera->SetParallelScale(camera->GetParallelScale() *
                             (forward ? 1.0 / kWheelZoom : kWheelZoom));
    d.window->Render();
  };
  d.style->handlers.timer = [&d] { d.onTimer(); };

  vtkSliderWidget* time = d.controls.timeSlider;
  d.observe(time, vtkCommand::StartInteractionEvent, [&d] {
    d.scrubbing = true;
    d.state.setPlaying(false);
  });
  d.observe(time, vtkCommand::InteractionEvent, [&d, time] {
    d.state.setFrame(static_cast<int>(std::lround(detail::sliderValue(time))) -
                     d.state.firstFrameNumber());
    d.sync();
    d.window->Render();
  });
  d.observe(time, vtkCommand::EndInteractionEvent, [&d] {
    d.scrubbing = false;
    d.sync();
    d.window->Render();
  });
  const auto& parameters = viewerParameters();
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    vtkSliderWidget* slider = d.controls.parameterSliders[i];
    d.observe(slider, vtkCommand::StartInteractionEvent, [&d, i] { d.draggedParameter = i; });
    // Recompute once, on release: a walk per mouse move would make dragging choppy.
    d.observe(slider, vtkCommand::EndInteractionEvent, [&d, i, slider] {
      d.draggedParameter.reset();
      d.state.setParameter(viewerParameters()[i].parameter, detail::sliderValue(slider));
      d.sync();
      d.window->Render();
    });
  }
  d.sync();
}

ViewerWindow::~ViewerWindow() {
  Impl& d = *impl_;
  // Widgets observe the interactor; switch them off before it goes.
  d.controls.timeSlider->EnabledOff();
  for (auto& slider : d.controls.parameterSliders)
    slider->EnabledOff();
}

void ViewerWindow::Impl::onKey() {
  const char* symbol = interactor->GetKeySym();
  if (!symbol)
    return;
  switch (state.handleKey(symbol)) {
  case KeyResult::Ignored:
    return;
  case KeyResult::Handled:
    break;
  case KeyResult::Screenshot:
    // On standard error too, as every command reports what it wrote.
    try {
      const std::string path = saveScreenshot().string();
      state.setMessage("screenshot saved to " + path);
      report("wrote " + path + " (screenshot of frame " +
             std::to_string(state.currentFrame().frame) + ")");
    } catch (const std::exception& e) {
      state.setMessage(std::string("screenshot failed: ") + e.what(), true);
      report(std::string("screenshot failed: ") + e.what());
    }
    break;
  case KeyResult::ResetCamera:
    skeletonCamera()->SetParallelScale(defaultZoom);
    state.setMessage("camera reset (the skeleton view follows the pelvis along x)");
    break;
  case KeyResult::Quit:
    if (running)
      interactor->TerminateApp();
    return;
  }
  sync();
  window->Render();
}

bool ViewerWindow::Impl::pick(int x, int y, bool click) {
  const ViewerSelection before = state.selection();
  // The normative chart is not a timeline: clicks on it select nothing.
  if (dashboard->normativeChart() && dashboard->normativeChart()->renderer()->IsInViewport(x, y))
    return false;
  GaitChart* chart = dashboard->chart();
  if (click && chart && chart->renderer()->IsInViewport(x, y)) {
    const auto area = detail::chartPlotArea(chart->renderer());
    if (!area || !area->contains(x, y))
      return false;
    const double percent = std::clamp(area->percentAt(x), 0.0, 100.0);
    const int cycle = chart->displayedCycle();
    if (!state.setFrameAtCyclePercent(cycle, percent))
      return false;
    sync();
    return true;
  }
  if (atlasPanel && atlasPanel->renderer()->IsInViewport(x, y)) {
    const auto w = detail::displayToWorldXY(atlasPanel->renderer(), x, y);
    const auto cell = w ? atlasPanel->cellAt((*w)[0], (*w)[1]) : std::nullopt;
    if (!cell)
      return false;
    if (click) {
      state.loadAtlasCell(*cell);
      state.selectAtlasCell(*cell);
      sync();
      return true;
    }
    state.selectAtlasCell(*cell);
  } else if (const auto joint =
                 detail::nearestJoint(dashboard->skeleton().renderer(), state.currentFrame(),
                                      state.displayMode(), x, y, kJointPickPixels)) {
    state.selectJoint(*joint);
  } else if (const auto w = detail::displayToWorldXY(dashboard->detJField().renderer(), x, y);
             w && dashboard->detJField().fieldCovers((*w)[0], (*w)[1])) {
    state.selectDetJPoint((*w)[0], (*w)[1]);
  } else if (const auto m = detail::displayToWorldXY(dashboard->workspace().renderer(), x, y);
             m && dashboard->workspace().fieldCovers((*m)[0], (*m)[1])) {
    state.selectWorkspacePoint((*m)[0], (*m)[1]);
  } else {
    return false; // nothing under the cursor: keep showing the last selection
  }
  const ViewerSelection& after = state.selection();
  const bool changed = after.kind != before.kind || after.joint != before.joint ||
                       after.thetaDeg != before.thetaDeg || after.zetaDeg != before.zetaDeg ||
                       after.forward != before.forward || after.up != before.up ||
                       after.atlasCell != before.atlasCell;
  if (changed)
    showInspector();
  return changed;
}

void ViewerWindow::Impl::onTimer() {
  const Clock::time_point now = Clock::now();
  const double seconds = std::chrono::duration<double>(now - lastTick).count();
  lastTick = now;
  if (exitAfter && std::chrono::duration<double>(now - started).count() >= *exitAfter) {
    interactor->TerminateApp();
    return;
  }
  bool redraw = state.tick(std::min(seconds, kMaxTickSeconds));
  if (bannerShown && !state.messageIsError() &&
      std::chrono::duration<double>(now - bannerSince).count() > kBannerSeconds) {
    bannerShown = false;
    redraw = true;
  }
  if (redraw) {
    sync();
    window->Render();
  }
}

void ViewerWindow::run(std::optional<double> exitAfterSeconds) {
  Impl& d = *impl_;
  d.exitAfter = exitAfterSeconds;
  d.interactor->Initialize();
  render();
  d.started = d.lastTick = Clock::now();
  d.interactor->CreateRepeatingTimer(kTimerMilliseconds);
  d.running = true;
  d.interactor->Start();
  d.running = false;
}

void ViewerWindow::render() {
  impl_->sync();
  impl_->window->Render();
}

void ViewerWindow::tick(double seconds) {
  if (impl_->state.tick(seconds))
    render();
}

} // namespace gaitscope::views
