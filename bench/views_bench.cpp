// Per-frame cost of the dashboard at 1280x720 (every view updated in place, then one render
// of the whole window) against a bare VTK scene drawing the same spheres and tubes in a
// window of the same size, measured in the same run. Report: docs/performance.md "Views".
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>

#include "gaitscope/solver/walk.h"
#include "gaitscope_views/offscreen.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace {

constexpr int kWidth = 1280, kHeight = 720;
// What the dashboard draws as spheres and tubes: 13 joint glyphs, the head, two markers
// in each of the det J field and the workspace map; 12 bone tubes.
constexpr int kGlyphSpheres = 13, kActorSpheres = 5, kTubes = 12;
// The dashboard's renderers in window order (Dashboard::addToWindow).
constexpr const char* kRendererNames[] = {"chart",  "detj",     "workspace",
                                          "header", "skeleton", "readout"};

struct Walk {
  gaitscope::solver::GaitModel model{gaitscope::params::GaitParameters{}};
  std::vector<gaitscope::solver::FrameData> frames = gaitscope::solver::simulateWalk(model);
};
const Walk& walk() {
  static const Walk w;
  return w;
}

bool haveDisplay(benchmark::State& state) {
  std::string why;
  if (gaitscope::views::displayAvailable(&why))
    return true;
  state.SkipWithError(("needs an X display (" + why + "); run under xvfb-run").c_str());
  return false;
}

// Wall time spent inside each renderer's Render() (from its StartEvent to its EndEvent),
// summed over the run: where a dashboard frame goes. Software GL rasterises lazily, so the
// remainder (swap, WaitForCompletion) is reported separately by the caller.
class RendererClock {
public:
  explicit RendererClock(vtkRenderWindow* window) {
    vtkRendererCollection* renderers = window->GetRenderers();
    renderers->InitTraversal();
    while (vtkRenderer* renderer = renderers->GetNextItem()) {
      const std::size_t slot = totals_.size();
      totals_.push_back(0.0);
      for (unsigned long event : {vtkCommand::StartEvent, vtkCommand::EndEvent}) {
        vtkNew<vtkCallbackCommand> command;
        command->SetClientData(this);
        command->SetCallback(event == vtkCommand::StartEvent ? &RendererClock::start
                                                             : &RendererClock::stop);
        renderer->AddObserver(event, command);
      }
      slots_.push_back({renderer, slot});
    }
  }
  /// Mean milliseconds per frame inside renderer `slot` (window order).
  double meanMs(std::size_t slot, double frames) const {
    return frames > 0 ? 1e3 * totals_[slot] / frames : 0.0;
  }
  std::size_t size() const { return totals_.size(); }
  void reset() { std::fill(totals_.begin(), totals_.end(), 0.0); }

private:
  using Clock = std::chrono::steady_clock;
  static void start(vtkObject*, unsigned long, void* self, void*) {
    static_cast<RendererClock*>(self)->began_ = Clock::now();
  }
  static void stop(vtkObject* caller, unsigned long, void* self, void*) {
    auto& clock = *static_cast<RendererClock*>(self);
    for (const auto& [renderer, slot] : clock.slots_)
      if (renderer == caller)
        clock.totals_[slot] += std::chrono::duration<double>(Clock::now() - clock.began_).count();
  }
  std::vector<std::pair<vtkObject*, std::size_t>> slots_;
  std::vector<double> totals_;
  Clock::time_point began_;
};

// The timed loop of every scene benchmark: the next frame, one render, wait for the GL.
void renderEveryFrame(benchmark::State& state, gaitscope::views::OffscreenScene& scene) {
  const auto frames = static_cast<int>(walk().frames.size());
  int frame = 0;
  for (auto _ : state) {
    scene.setFrame(frame);
    scene.window()->Render();
    scene.window()->WaitForCompletion();
    frame = (frame + 1) % frames;
  }
}

void BM_DashboardFrame(benchmark::State& state) {
  if (!haveDisplay(state))
    return;
  const Walk& w = walk();
  gaitscope::views::OffscreenScene scene(gaitscope::views::ViewKind::Dashboard, w.frames, w.model,
                                         kWidth, kHeight);
  scene.window()->Render(); // first render compiles shaders: not part of a frame
  RendererClock clock(scene.window());
  renderEveryFrame(state, scene);
  state.SetItemsProcessed(state.iterations());
  for (std::size_t i = 0; i < clock.size() && i < std::size(kRendererNames); ++i)
    state.counters[std::string(kRendererNames[i]) + "_ms"] =
        clock.meanMs(i, static_cast<double>(state.iterations()));
}
BENCHMARK(BM_DashboardFrame)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Marginal wall cost of each dashboard viewport: the same frame loop with renderer `range(0)`
// (window order) not drawn. Unlike the *_ms counters this includes the software
// rasteriser's share, which runs on its own threads and is paid in WaitForCompletion().
void BM_DashboardWithoutRenderer(benchmark::State& state) {
  if (!haveDisplay(state))
    return;
  const Walk& w = walk();
  gaitscope::views::OffscreenScene scene(gaitscope::views::ViewKind::Dashboard, w.frames, w.model,
                                         kWidth, kHeight);
  const auto skipped = static_cast<int>(state.range(0));
  state.SetLabel(std::string("without ") + kRendererNames[skipped]);
  vtkRendererCollection* renderers = scene.window()->GetRenderers();
  static_cast<vtkRenderer*>(renderers->GetItemAsObject(skipped))->DrawOff();
  scene.window()->Render();
  renderEveryFrame(state, scene);
}
BENCHMARK(BM_DashboardWithoutRenderer)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->DenseRange(0, 5);

// Where the dashboard's time goes: each view alone, full window, same update + render.
void BM_SingleViewFrame(benchmark::State& state) {
  if (!haveDisplay(state))
    return;
  const Walk& w = walk();
  const auto kind = static_cast<gaitscope::views::ViewKind>(state.range(0));
  state.SetLabel(gaitscope::views::toString(kind));
  gaitscope::views::OffscreenScene scene(kind, w.frames, w.model, kWidth, kHeight);
  scene.window()->Render();
  renderEveryFrame(state, scene);
}
BENCHMARK(BM_SingleViewFrame)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->DenseRange(static_cast<int>(gaitscope::views::ViewKind::Skeleton),
                 static_cast<int>(gaitscope::views::ViewKind::Workspace));

// The fixed cost of a frame: a window of the same size with one empty renderer (clear, blit,
// WaitForCompletion). Both the dashboard and the bare scene pay it.
void BM_EmptyWindow(benchmark::State& state) {
  if (!haveDisplay(state))
    return;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kWidth, kHeight);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  window->Render();
  for (auto _ : state) {
    window->Render();
    window->WaitForCompletion();
  }
}
BENCHMARK(BM_EmptyWindow)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_BareSpheresAndTubes(benchmark::State& state) {
  if (!haveDisplay(state))
    return;
  const Walk& w = walk();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kWidth, kHeight);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);

  vtkNew<vtkPolyData> joints; // the same per-frame joint positions drive glyphs and tubes
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(kGlyphSpheres);
  joints->SetPoints(points);
  vtkNew<vtkCellArray> bones;
  for (const auto& bone : gaitscope::solver::kBones) {
    const vtkIdType ids[2] = {static_cast<vtkIdType>(gaitscope::solver::index(bone[0])),
                              static_cast<vtkIdType>(gaitscope::solver::index(bone[1]))};
    bones->InsertNextCell(2, ids);
  }
  vtkNew<vtkPolyData> skeleton;
  skeleton->SetPoints(points);
  skeleton->SetLines(bones);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkGlyph3DMapper> glyphs;
  glyphs->SetInputData(joints);
  glyphs->SetSourceConnection(sphere->GetOutputPort());
  glyphs->SetScaleFactor(0.07);
  vtkNew<vtkActor> glyphActor;
  glyphActor->SetMapper(glyphs);
  renderer->AddActor(glyphActor);
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(skeleton);
  tubes->SetRadius(0.03);
  tubes->SetNumberOfSides(10);
  vtkNew<vtkPolyDataMapper> tubeMapper;
  tubeMapper->SetInputConnection(tubes->GetOutputPort());
  vtkNew<vtkActor> tubeActor;
  tubeActor->SetMapper(tubeMapper);
  renderer->AddActor(tubeActor);
  std::vector<vtkSmartPointer<vtkActor>> markers;
  for (int i = 0; i < kActorSpheres; ++i) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    markers.push_back(actor);
  }
  auto place = [&](int frame) {
    const auto& f = w.frames[static_cast<std::size_t>(frame)];
    for (int j = 0; j < kGlyphSpheres; ++j)
      points->SetPoint(j, f.joints[j].x, f.joints[j].y, f.joints[j].z);
    points->Modified();
    for (int i = 0; i < kActorSpheres; ++i)
      markers[static_cast<std::size_t>(i)]->SetPosition(f.joints[8].x + 0.2 * i, 0.1, 0.0);
  };
  place(0);
  renderer->ResetCamera();
  window->Render();
  int frame = 0;
  for (auto _ : state) {
    place(frame);
    window->Render();
    window->WaitForCompletion();
    frame = (frame + 1) % static_cast<int>(w.frames.size());
  }
  state.SetItemsProcessed(state.iterations());
  static_assert(kTubes == static_cast<int>(gaitscope::solver::kBoneCount));
}
BENCHMARK(BM_BareSpheresAndTubes)->Unit(benchmark::kMillisecond)->MinTime(3.0);

} // namespace

BENCHMARK_MAIN();
