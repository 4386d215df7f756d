#include "gaitscope_views/dashboard.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include "fixed_pitch_text.h"
#include "gaitscope_views/detj_field_view.h"
#include "gaitscope_views/gait_chart.h"
#include "gaitscope_views/normative_chart.h"
#include "gaitscope_views/skeleton_view.h"
#include "gaitscope_views/text_layout.h"
#include "gaitscope_views/view_registry.h"
#include "gaitscope_views/workspace_view.h"
#include "view_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views {
namespace {

// Viewports (xmin, ymin, xmax, ymax) in the normalized window.
constexpr double kHeaderBottom = 0.93;
constexpr double kRowSplit = 0.45;
constexpr std::array<double, 4> kHeaderViewport{0.0, kHeaderBottom, 1.0, 1.0};
constexpr std::array<double, 4> kSkeletonViewport{0.0, kRowSplit, 0.5, kHeaderBottom};
constexpr std::array<double, 4> kChartViewport{0.5, kRowSplit, 1.0, kHeaderBottom};
constexpr std::array<double, 4> kDetJViewport{0.0, 0.0, 0.36, kRowSplit};
constexpr std::array<double, 4> kWorkspaceViewport{0.36, 0.0, 0.72, kRowSplit};
constexpr std::array<double, 4> kReadoutViewport{0.72, 0.0, 1.0, kRowSplit};
// The walk views in their places, made by the view registry (a new panel: one row); the
// header and the readout are the dashboard's own.
constexpr std::pair<ViewKind, Viewport> kPanels[] = {{ViewKind::Skeleton, kSkeletonViewport},
                                                     {ViewKind::Chart, kChartViewport},
                                                     {ViewKind::DetJ, kDetJViewport},
                                                     {ViewKind::Workspace, kWorkspaceViewport}};

std::string formatCondition(double value) {
  if (!std::isfinite(value))
    return "inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

} // namespace

struct Dashboard::Impl {
  std::span<const FrameData> frames;
  double threshold = 0.0;
  int current = 0;
  std::vector<std::string> phaseLabels; ///< the model's, by phase number − 1
  /// Shown after the slash in the header (minus one) when render computed only part of the
  /// walk; 0: the last frame held (an endless walk keeps a moving window).
  int walkFrames = 0;
  struct Panel {
    std::unique_ptr<View> view;
    Viewport viewport;
  };
  std::vector<Panel> panels; ///< kPanels' views
  // The panels by type, for what only one of them has.
  SkeletonView* skeleton = nullptr;
  GaitChart* chart = nullptr;          ///< nullptr when the normative chart is shown
  NormativeChart* normative = nullptr; ///< shown in the chart's place when set
  DetJFieldView* detJ = nullptr;
  WorkspaceView* workspace = nullptr;
  vtkNew<vtkRenderer> header;
  vtkNew<vtkRenderer> readout;
  // Live text: drawn from glyph atlases, no FreeType per frame (see fixed_pitch_text.h).
  std::unique_ptr<detail::FixedPitchText> headerLine;
  std::array<std::unique_ptr<detail::FixedPitchText>, 2> legLines;
  vtkSmartPointer<vtkTextActor> readoutTitle, thresholdLine;
  std::unique_ptr<ResizeHook> headerResize, readoutResize;
  bool compactHeader = false; // the short header where the long one does not fit
  std::string headerText, readoutText;

  template <class V> V* panel() const {
    for (const Panel& p : panels)
      if (auto* view = dynamic_cast<V*>(p.view.get()))
        return view;
    return nullptr;
  }
  /// Each renderer or panel with its place, in window order: the panels drawn from
  /// snapshots first (copying a snapshot into the window waits for everything already drawn
  /// in this frame, software GL copies synchronously), then the others in kPanels' order
  /// between the header and the readout.
  struct Placement {
    const View* view; ///< nullptr: `renderer`
    vtkRenderer* renderer;
    Viewport viewport;
  };
  std::vector<Placement> windowOrder() const;
  /// The label of a walking frame's phase.
  const std::string& phaseLabel(const FrameData& f) const {
    return phaseLabels[static_cast<std::size_t>(f.state - 1)];
  }
  void updateText();
  void layoutHeader(int width, int height);
  void layoutReadout(int width, int height);
};

// Longest lines of the live text, characters (for the fixed-pitch layout).
constexpr int kHeaderColumns = 92, kCompactHeaderColumns = 62, kReadoutColumns = 30;
constexpr int kReadoutLinesPerLeg = 6;
// DejaVu Sans Mono: advance and line pitch per pixel of font size (a little generous).
constexpr double kMonoAdvance = 0.61, kMonoPitch = 1.2;

void Dashboard::Impl::layoutHeader(int width, int height) {
  using namespace detail;
  const double room = width - 2 * kPadPixels;
  compactHeader = room / (kMonoAdvance * kHeaderColumns) < 10.0;
  const int columns = compactHeader ? kCompactHeaderColumns : kHeaderColumns;
  const int size = std::max(
      kLabelFloor, static_cast<int>(std::min(0.34 * height, room / (kMonoAdvance * columns))));
  headerLine->setFontSize(size);
  headerLine->setPosition(static_cast<double>(kPadPixels) / width, 0.5);
  updateText();
}

void Dashboard::Impl::layoutReadout(int width, int height) {
  using namespace detail;
  readoutTitle->GetTextProperty()->SetFontSize(scaledFontSize(kTitleFont, kTitleFloor, height));
  const int titleHeight =
      fitText(readoutTitle, {"Readout per leg", "Readout"}, width - 2 * kPadPixels);
  placeText(readoutTitle, kPadPixels, height - kPadPixels);
  const int noteFont = scaledFontSize(kNoteFont, kNoteFloor, height);
  thresholdLine->GetTextProperty()->SetFontSize(noteFont);
  const int noteHeight = measureText(thresholdLine->GetTextProperty(), "Mg")[1];
  placeText(thresholdLine, kPadPixels, kPadPixels);
  // Both legs' blocks between the title and the threshold line, as large as fits.
  const double room = height - titleHeight - noteHeight - 5 * kPadPixels;
  const double byHeight = room / (kMonoPitch * 2 * kReadoutLinesPerLeg);
  const double byWidth = (width - 2 * kPadPixels) / (kMonoAdvance * kReadoutColumns);
  const int size =
      std::max(kLabelFloor, static_cast<int>(std::min({0.045 * height, byHeight, byWidth})));
  int top = height - kPadPixels - titleHeight - kPadPixels;
  for (auto& line : legLines) {
    line->setFontSize(size);
    line->setPosition(static_cast<double>(kPadPixels) / width, static_cast<double>(top) / height);
    top -= kReadoutLinesPerLeg * line->cellSize()[1] + kPadPixels;
  }
}

void Dashboard::Impl::updateText() {
  if (frames.empty())
    return;
  const FrameData& f = frames[static_cast<std::size_t>(current)];
  char text[256];
  const int last = walkFrames > 0 ? walkFrames - 1 : frames.back().frame;
  const double headingDeg = f.heading * 180.0 / 3.14159265358979323846;
  if (compactHeader && !f.walking())
    std::snprintf(text, sizeof text, "frame %d/%d  t %.2f s  State 0 (rest/turn)  %.0f\xc2\xb0",
                  f.frame, last, f.time, headingDeg);
  else if (compactHeader)
    std::snprintf(text, sizeof text, "frame %d/%d  t %.2f s  %s  cycle %d %.1f%%  %s", f.frame,
                  last, f.time, phaseLabel(f).c_str(), f.cycle, f.cyclePercent,
                  f.direction > 0 ? "+x" : "-x");
  else if (!f.walking())
    std::snprintf(
        text, sizeof text,
        "gaitscope   frame %d / %d   t = %.2f s   State 0 (rest / turn)   heading %.0f\xc2\xb0",
        f.frame, last, f.time, headingDeg);
  else
    std::snprintf(text, sizeof text,
                  "gaitscope   frame %d / %d   t = %.2f s   %s   cycle %d at %.1f %%   walking %s",
                  f.frame, last, f.time, phaseLabel(f).c_str(), f.cycle, f.cyclePercent,
                  f.direction > 0 ? "+x" : "-x");
  headerText = text;
  headerLine->setText(text);

  readoutText.clear();
  for (Side side : detail::kSides) {
    const LegFrame& leg = f.leg(side);
    const bool singular = detail::isSingular(f, side, threshold);
    // Six lines of at most kReadoutColumns characters.
    std::snprintf(text, sizeof text,
                  "%s leg%s\n |det J| = %.4f m\xc2\xb2\n |sin \xce\xb6| = %.4f\n"
                  " \xcf\x83min %.4f \xcf\x83max %.3f m/rad\n"
                  " \xcf\x83max/\xcf\x83min = cond J = %s\n IK branch: %s",
                  side == Side::Right ? "Right" : "Left", singular ? "  SINGULAR" : "",
                  std::abs(leg.detJ), leg.absSinKnee, leg.sigmaMin, leg.sigmaMax,
                  formatCondition(leg.conditionNumber).c_str(), toString(leg.branch));
    // The singular leg's block turns the highlight colour (bold), like its bones.
    auto& line = *legLines[static_cast<std::size_t>(side)];
    line.setStyle({singular ? detail::kSingularColour : detail::legColour(side), singular});
    line.setText(text);
    readoutText += std::string(text) + "\n";
  }
  std::snprintf(text, sizeof text, "singular: |sin \xce\xb6| < %.3g", threshold);
  thresholdLine->SetInput(forDisplay(text).c_str());
}

Dashboard::Dashboard(std::span<const FrameData> frames, const GaitModel& model,
                     const RealismReport* normative)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.frames = frames;
  d.threshold = model.singularThreshold();
  for (const GaitPhase& phase : model.cycle().phases())
    d.phaseLabels.push_back(phase.label);
  const ViewSource source{.frames = frames, .model = &model, .normative = normative};
  for (const auto& [kind, viewport] : kPanels)
    d.panels.push_back({makeView(kind, source), viewport});
  d.skeleton = d.panel<SkeletonView>();
  d.chart = d.panel<GaitChart>();
  d.normative = d.panel<NormativeChart>();
  d.detJ = d.panel<DetJFieldView>();
  d.workspace = d.panel<WorkspaceView>();

  // Text only: no depth to clear (a scissored clear is a full pass in software GL).
  d.header->SetBackground(0.16, 0.18, 0.22);
  d.header->PreserveDepthBufferOn();
  d.headerLine = std::make_unique<detail::FixedPitchText>(14, 0.01, 0.5,
                                                          detail::FixedPitchText::Anchor::Middle);
  d.headerLine->setStyle({{1.0, 1.0, 1.0}, true});
  d.header->AddActor2D(d.headerLine->actor());

  d.readout->SetBackground(1.0, 1.0, 1.0);
  d.readout->PreserveDepthBufferOn();
  d.readoutTitle = detail::makeTitle();
  d.readout->AddActor2D(d.readoutTitle);
  for (Side side : detail::kSides) {
    auto line = std::make_unique<detail::FixedPitchText>(
        13, 0.04, side == Side::Right ? 0.86 : 0.46, detail::FixedPitchText::Anchor::Top);
    d.readout->AddActor2D(line->actor());
    d.legLines[static_cast<std::size_t>(side)] = std::move(line);
  }
  d.thresholdLine = detail::makeText(12);
  d.readout->AddActor2D(d.thresholdLine);
  d.headerResize =
      std::make_unique<ResizeHook>(d.header, [&d](int w, int h) { d.layoutHeader(w, h); });
  d.readoutResize =
      std::make_unique<ResizeHook>(d.readout, [&d](int w, int h) { d.layoutReadout(w, h); });
  d.updateText();
}

Dashboard::~Dashboard() = default;

std::vector<Dashboard::Impl::Placement> Dashboard::Impl::windowOrder() const {
  std::vector<Placement> all{{nullptr, header, kHeaderViewport}};
  for (const Panel& p : panels)
    all.push_back({p.view.get(), nullptr, p.viewport});
  all.push_back({nullptr, readout, kReadoutViewport});
  std::stable_partition(all.begin(), all.end(),
                        [](const Placement& p) { return p.view && p.view->drawsFromSnapshot(); });
  return all;
}

std::vector<vtkRenderer*> Dashboard::renderers() const {
  std::vector<vtkRenderer*> all;
  for (const Impl::Placement& p : impl_->windowOrder()) {
    if (!p.view) {
      all.push_back(p.renderer);
      continue;
    }
    const std::vector<vtkRenderer*> own = p.view->renderers();
    all.insert(all.end(), own.begin(), own.end());
  }
  return all;
}

void Dashboard::addToWindow(vtkRenderWindow* window, const Viewport& area) const {
  for (const Impl::Placement& p : impl_->windowOrder()) {
    const Viewport place = viewportWithin(area, p.viewport);
    if (p.view) {
      p.view->addToWindow(window, place);
    } else {
      p.renderer->SetViewport(place[0], place[1], place[2], place[3]);
      window->AddRenderer(p.renderer);
    }
  }
}

void Dashboard::setFrame(int index) {
  Impl& d = *impl_;
  for (Impl::Panel& p : d.panels)
    p.view->setFrame(index);
  d.current = d.skeleton->frame(); // the clamped index
  d.updateText();
}

void Dashboard::setFrames(std::span<const FrameData> frames) {
  Impl& d = *impl_;
  d.frames = frames;
  for (Impl::Panel& p : d.panels)
    p.view->setFrames(frames);
  d.current = d.skeleton->frame();
  d.updateText();
}

std::vector<View*> Dashboard::children() const {
  std::vector<View*> all;
  for (const Impl::Panel& p : impl_->panels)
    all.push_back(p.view.get());
  return all;
}

std::vector<vtkTextActor*> Dashboard::textActors() const {
  const Impl& d = *impl_;
  std::vector<vtkTextActor*> all;
  for (const Impl::Panel& p : d.panels) {
    const std::vector<vtkTextActor*> view = p.view->textActors();
    all.insert(all.end(), view.begin(), view.end());
  }
  all.push_back(d.readoutTitle);
  all.push_back(d.thresholdLine);
  return all;
}

std::vector<std::pair<vtkActor2D*, vtkRenderer*>> Dashboard::atlasTextActors() const {
  const Impl& d = *impl_;
  return {{d.headerLine->actor(), d.header},
          {d.legLines[0]->actor(), d.readout},
          {d.legLines[1]->actor(), d.readout},
          {d.skeleton->statusActor(), d.skeleton->renderer()}};
}

int Dashboard::frame() const {
  return impl_->current;
}

void Dashboard::setSingularThreshold(double threshold) {
  Impl& d = *impl_;
  d.threshold = threshold;
  for (Impl::Panel& p : d.panels)
    p.view->setSingularThreshold(threshold);
  d.updateText();
}

void Dashboard::setDisplayMode(DisplayMode mode) {
  for (Impl::Panel& p : impl_->panels)
    p.view->setDisplayMode(mode);
}

void Dashboard::setWalkFrameCount(int frames) {
  impl_->walkFrames = frames;
  for (Impl::Panel& p : impl_->panels)
    p.view->setWalkFrameCount(frames);
  impl_->updateText();
}

SkeletonView& Dashboard::skeleton() const {
  return *impl_->skeleton;
}
GaitChart* Dashboard::chart() const {
  return impl_->chart;
}
NormativeChart* Dashboard::normativeChart() const {
  return impl_->normative;
}
DetJFieldView& Dashboard::detJField() const {
  return *impl_->detJ;
}
WorkspaceView& Dashboard::workspace() const {
  return *impl_->workspace;
}
std::string Dashboard::headerText() const {
  return impl_->headerText;
}
std::string Dashboard::readoutText() const {
  return impl_->readoutText;
}

} // namespace gaitscope::views
