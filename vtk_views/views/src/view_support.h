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

#include "gaitscope/solver/frame.h"

class vtkColorTransferFunction;
class vtkImageData;
class vtkRenderer;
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

constexpr const Rgb& legColour(solver::Side side) {
  return side == solver::Side::Right ? kRightLegColour : kLeftLegColour;
}
constexpr const char* legName(solver::Side side) {
  return side == solver::Side::Right ? "right" : "left";
}
constexpr std::array<solver::Side, 2> kSides{solver::Side::Right, solver::Side::Left};

/// The knee is singular when |sin ζ| < threshold. Recomputed from absSinKnee so a live
/// threshold change is followed (FrameData::singular holds the solver's threshold).
inline bool isSingular(const solver::FrameData& frame, solver::Side side, double threshold) {
  return frame.leg(side).absSinKnee < threshold;
}

/// Foot minus hip of one leg in the walker's sagittal plane: (forward, up), metres.
glm::dvec2 footRelativeToHipSagittal(const solver::FrameData& frame, solver::Side side);
/// Knee minus hip, same plane.
glm::dvec2 kneeRelativeToHipSagittal(const solver::FrameData& frame, solver::Side side);

/// Whether world (x, y) lies within the bounds of a 2D image (the fields' picking test).
bool imageCovers(vtkImageData* image, double x, double y);

/// A text actor in the DejaVu face (gaitscope_views/text_layout.h), placed in viewport pixels.
vtkSmartPointer<vtkTextActor> makeText(int fontSize, bool bold = false);

/// A frame index clamped into 0…frameCount − 1 (0 for an empty walk): every view's setFrame.
inline int clampFrame(int index, std::size_t frameCount) {
  return std::clamp(index, 0, std::max(static_cast<int>(frameCount) - 1, 0));
}

/// Padding of every view's text from its viewport's edges, pixels.
inline constexpr int kPadPixels = 5;
/// Font sizes of the views, as fractions of their viewport's height with a floor (pixels):
/// titles, notes under them, axis and legend labels.
inline constexpr double kTitleFont = 0.046, kNoteFont = 0.037, kLabelFont = 0.035;
inline constexpr int kTitleFloor = 10, kNoteFloor = 9, kLabelFloor = 9;

/// A view title (bold), anchored at its top-left corner (placeText).
vtkSmartPointer<vtkTextActor> makeTitle();
/// Puts a text actor's anchor at viewport pixel (x, y).
void placeText(vtkTextActor* text, int x, int y);

/// Points a parallel-projection camera along −z at the rectangle [xMin, xMax] × [yMin, yMax]
/// with the same scale on both axes, fitted into the viewport (`width` × `height` pixels)
/// less the margins (pixels) and centred there. Returns the world length of one pixel.
/// Leaves the camera untouched (and its MTime) when nothing changed.
double frameRectangle(vtkRenderer* renderer, double xMin, double xMax, double yMin, double yMax,
                      int width, int height, int marginLeft, int marginRight, int marginBottom,
                      int marginTop);

/// Diverging colour map (blue, white at 0, red) on [−extent, extent].
vtkSmartPointer<vtkColorTransferFunction> makeDivergingMap(double extent);

} // namespace gaitscope::views::detail
