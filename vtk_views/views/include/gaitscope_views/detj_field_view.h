#pragma once
/// @file detj_field_view.h
/// The (θ, ζ) plane coloured by det J = u·L·sin ζ, with the singular band |sin ζ| < threshold
/// outlined and tinted, and each leg's trajectory (θ(t), ζ(t)) drawn over it.

#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope_views/view.h"

class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// The det J field view. World coordinates are degrees: x = θ, y = ζ.
class DetJFieldView : public View {
public:
  /// Field extent, degrees (widened when a trajectory leaves it). ζ < 0 is not reachable
  /// (the knee bends one way) but is drawn so the band around ζ = 0 and the sign change of
  /// det J are visible.
  static constexpr double kThetaMinDeg = -60.0, kThetaMaxDeg = 60.0;
  static constexpr double kZetaMinDeg = -20.0, kZetaMaxDeg = 120.0;
  static constexpr double kSampleStepDeg = 1.0; ///< grid spacing of the field image

  /// `frames` must outlive the view. Shows frame 0.
  DetJFieldView(std::span<const solver::FrameData> frames, const solver::GaitModel& model);
  ~DetJFieldView();
  DetJFieldView(const DetJFieldView&) = delete;
  DetJFieldView& operator=(const DetJFieldView&) = delete;

  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  bool drawsFromSnapshot() const override { return true; }
  /// Takes a new walk (same model) in place of the frames it holds, which must outlive it
  /// (the viewer's walk grew, moved or turned); keeps the current index, clamped.
  void setFrames(std::span<const solver::FrameData> frames) override;
  void setFrame(int index) override;
  int frame() const override;
  void setSingularThreshold(double threshold) override;
  /// Whether (θ, ζ) in degrees lies on the drawn field (picking in the viewer).
  bool fieldCovers(double thetaDeg, double zetaDeg) const;

  // Pipeline facts for tests.
  /// det J (m²) stored in the field image at the grid sample nearest to (θ, ζ) in degrees.
  double fieldValueAt(double thetaDeg, double zetaDeg) const;
  /// Grid points of the field image.
  int fieldSampleCount() const;
  /// Points in the trajectory polyline of `side` (one per frame).
  int trajectoryPointCount(solver::Side side) const;
  /// The current-point marker of `side`, (θ, ζ) in degrees.
  glm::dvec2 currentPointDeg(solver::Side side) const;
  /// ζ (degrees) of every point on the band's contour lines (|sin ζ| = threshold).
  std::vector<double> bandContourZetaDeg() const;

  /// Every text actor the view draws (titles, notes, axes, legends), for layout tests.
  std::vector<vtkTextActor*> textActors() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
