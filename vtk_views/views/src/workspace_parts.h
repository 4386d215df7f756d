#pragma once
// Pieces of the workspace map that are computed once per model or threshold: reach and knee
// flexion (law of cosines), the dashed band edges, and the "1 m/s" scale bar.

#include <optional>
#include <utility>

#include <glm/vec2.hpp>

#include <vtkSmartPointer.h>

#include "gaitscope/solver/kinematics.h"

class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views::detail {

/// Knee flexion that puts the foot at distance r from the hip (r² = u² + L² + 2uL cos ζ);
/// nullopt out of reach.
std::optional<double> kneeFlexionForReach(const solver::LegGeometry& leg, double r);
/// Distance of the foot from the hip at knee flexion ζ.
double reachAt(const solver::LegGeometry& leg, double zeta);
/// Radii of the band edges |sin ζ| = threshold: {near the straight leg, near the folded leg}.
std::pair<double, double> bandEdgeRadii(const solver::LegGeometry& leg, double threshold);
/// Both band edges as dashed circles (3° on, 3° off, a dash starting at 0°) in `edges`.
void fillBandEdges(vtkPolyData* edges, const solver::LegGeometry& leg, double threshold);
/// A bar of kEllipseMetresPerMetrePerSecond metres ending at `rightEnd` (world, static
/// layer) with end ticks; returns its "1 m/s" label (anchored above its middle).
vtkSmartPointer<vtkTextActor> addScaleBar(vtkRenderer* renderer, glm::dvec2 rightEnd);

} // namespace gaitscope::views::detail
