#include "gaitscope_views/view.h"

#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

using namespace gaitscope::solver;

namespace gaitscope::views {

Viewport viewportWithin(const Viewport& area, const Viewport& part) {
  const double width = area[2] - area[0], height = area[3] - area[1];
  return {area[0] + part[0] * width, area[1] + part[1] * height, area[0] + part[2] * width,
          area[1] + part[3] * height};
}

View::~View() = default;

void View::addToWindow(vtkRenderWindow* window, const Viewport& area) const {
  for (vtkRenderer* renderer : renderers()) {
    renderer->SetViewport(area[0], area[1], area[2], area[3]);
    window->AddRenderer(renderer);
  }
}

void View::removeFromWindow(vtkRenderWindow* window) const {
  for (vtkRenderer* renderer : renderers())
    window->RemoveRenderer(renderer);
}

// What a view that does not show it ignores (view.h).
void View::setFrames(std::span<const FrameData>) {}
void View::setFrame(int) {}
int View::frame() const {
  return 0;
}
void View::setSingularThreshold(double) {}
void View::setDisplayMode(DisplayMode) {}
void View::setWalkFrameCount(int) {}

} // namespace gaitscope::views
