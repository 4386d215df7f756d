#pragma once
// Private helpers shared by the view pipelines: colours, text, camera framing, and the
// few per-frame facts the views derive from FrameData (never kinematics).

#include <algorithm>
#include <array>
#include <cstddef>
#include <span>
#include <string>

#include <glm/vec2.hpp>

#include <vtkSmartPointer.h>

#include "gaitscope/frame.h"

class vtkActor2D;
class vtkColorTransferFunction;
class vtkImageData;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;
class vtkLookupTable;

namespace gaitscope::views::detail {

using Rgb = std::array<double, 3>;

/// One palette for every view, so a leg has the same colour everywhere.
inline constexpr Rgb kRightLegColour{0.80, 0.15, 0.10}; // red family
inline constexpr Rgb kLeftLegColour{0.10, 0.35, 0.80};  // blue family
inline constexpr Rgb kBodyColour{0.55, 0.55, 0.58};
inline constexpr Rgb kSingularColour{1.00, 0.55, 0.00}; // the band and highlights: orange
inline constexpr Rgb kBackground{0.97, 0.97, 0.97};
inline constexpr Rgb kTextColour{0.05, 0.05, 0.05};

constexpr const Rgb& legColour(Side side) {
  return side == Side::Right ? kRightLegColour : kLeftLegColour;
}
constexpr const char* legName(Side side) {
  return side == Side::Right ? "right" : "left";
}
constexpr std::array<Side, 2> kSides{Side::Right, Side::Left};

/// The knee is singular when |sin ζ| < threshold. Recomputed from absSinKnee so a live
/// threshold change is followed (FrameData::singular holds the solver's threshold).
inline bool isSingular(const FrameData& frame, Side side, double threshold) {
  return frame.leg(side).absSinKnee < threshold;
}

/// Foot minus hip of one leg in the walker's sagittal plane: (forward, up), metres.
glm::dvec2 footRelativeToHipSagittal(const FrameData& frame, Side side);
/// Knee minus hip, same plane.
glm::dvec2 kneeRelativeToHipSagittal(const FrameData& frame, Side side);

/// Whether world (x, y) lies within the bounds of a 2D image (the fields' picking test).
bool imageCovers(vtkImageData* image, double x, double y);

/// A text actor with VTK's compiled-in Arial, placed in normalized viewport coordinates.
vtkSmartPointer<vtkTextActor> makeText(double x, double y, int fontSize, bool bold = false);

/// A frame index clamped into 0…frameCount − 1 (0 for an empty walk): every view's setFrame.
inline int clampFrame(int index, std::size_t frameCount) {
  return std::clamp(index, 0, std::max(static_cast<int>(frameCount) - 1, 0));
}
/// A view title at the top-left of its viewport.
vtkSmartPointer<vtkTextActor> makeTitle(const std::string& title);
/// A smaller note just below the title, placed in pixels from the viewport's top-left
/// corner so it never overlaps the title whatever the viewport size.
vtkSmartPointer<vtkTextActor> makeSubtitle();

/// A vertical scalar bar at the right edge of the viewport.
vtkSmartPointer<vtkScalarBarActor> makeScalarBar(const std::string& title);

/// Keeps a parallel-projection camera looking along −z at the rectangle
/// [xMin, xMax] × [yMin, yMax] (plus margins, as fractions of the viewport) whatever the
/// viewport's aspect ratio: re-frames on every render of `renderer`.
void frameRectangleOnEveryRender(vtkRenderer* renderer, double xMin, double xMax, double yMin,
                                 double yMax, double marginLeft, double marginRight,
                                 double marginBottom, double marginTop);

/// A horizontal axis at world height y from xMin to xMax, labels below, values = world x.
vtkSmartPointer<vtkActor2D> makeHorizontalAxis(double y, double xMin, double xMax, int labels,
                                               const std::string& title);
/// A vertical axis at world x from yMin to yMax, labels on the left, values = world y.
vtkSmartPointer<vtkActor2D> makeVerticalAxis(double x, double yMin, double yMax, int labels,
                                             const std::string& title);

/// Axes whose labels are not the world coordinates: from world xMin to xMax (or yMin to
/// yMax) the labels run from `from` to `to` (the atlas's key values over its cells).
vtkSmartPointer<vtkActor2D> makeHorizontalValueAxis(double y, double xMin, double xMax, double from,
                                                    double to, int labels,
                                                    const std::string& title);
vtkSmartPointer<vtkActor2D> makeVerticalValueAxis(double x, double yMin, double yMax, double from,
                                                  double to, int labels, const std::string& title);

/// Diverging colour map (blue, white at 0, red) on [−extent, extent].
vtkSmartPointer<vtkColorTransferFunction> makeDivergingMap(double extent);

} // namespace gaitscope::views::detail
