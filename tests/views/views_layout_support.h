#pragma once
// Boxes of rendered text in viewport pixels, shared by the layout tests (views_layout_test,
// views_atlas_layout_test, views_normative_layout_test).
#include <ostream>
#include <string>

#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

namespace gaitscope::testing {

/// A named box [x0, x1) × [y0, y1) in pixels.
struct Box {
  std::string what;
  double x0, x1, y0, y1;
  bool overlaps(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
  /// Inside `o`, allowing half a pixel of rounding.
  bool inside(const Box& o) const {
    return x0 >= o.x0 - 0.5 && x1 <= o.x1 + 0.5 && y0 >= o.y0 - 0.5 && y1 <= o.y1 + 0.5;
  }
};

inline std::ostream& operator<<(std::ostream& out, const Box& b) {
  return out << "'" << b.what << "' [" << b.x0 << ", " << b.x1 << "] x [" << b.y0 << ", " << b.y1
             << "]";
}

/// A text actor's box in its viewport's pixels: vtkTextActor::GetBoundingBox is relative
/// to the actor's anchor.
inline Box textBox(vtkTextActor* text, vtkRenderer* renderer) {
  double box[4];
  text->GetBoundingBox(renderer, box);
  const double* anchor = text->GetPositionCoordinate()->GetComputedDoubleViewportValue(renderer);
  return {text->GetInput(), anchor[0] + box[0], anchor[0] + box[1] + 1, anchor[1] + box[2],
          anchor[1] + box[3] + 1};
}

} // namespace gaitscope::testing
