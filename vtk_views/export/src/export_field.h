#pragma once
// The (θ, ζ) plane of an export: the det J field (detj_field.vti) and each leg's path over
// it (trajectory.vtp). Both use degrees on x (θ) and y (ζ), z = 0, so they overlay.

#include <vector>

#include <vtkSmartPointer.h>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"

class vtkImageData;
class vtkPolyData;

namespace gaitscope::views::exporting {

/// A rectangle of the (θ, ζ) plane, degrees.
struct AngleRange {
  double thetaMinDeg = -60.0;
  double thetaMaxDeg = 60.0;
  double zetaMinDeg = 0.0;
  double zetaMaxDeg = 120.0;
};

/// Grid spacing of the det J field, degrees.
inline constexpr double kFieldSpacingDeg = 0.5;

/// Point arrays detJ (m²), abs_sin_zeta and singular (0/1) over `range`, from the core's
/// describeLeg for the model's leg lengths and singular threshold.
vtkSmartPointer<vtkImageData> makeDetJField(const solver::GaitModel& model,
                                            const AngleRange& range);

/// Collects each leg's (θ, ζ) per frame (5 doubles + flags per frame: the only per-frame
/// memory an export keeps) and builds the trajectory polylines at the end.
class TrajectoryRecorder {
public:
  /// Reserves room for `frames` samples (no doubling of the buffer on long runs).
  explicit TrajectoryRecorder(int frames) { samples_.reserve(static_cast<std::size_t>(frames)); }
  void add(const solver::FrameData& frame);
  /// The default field range widened (in steps of 10°) to contain every recorded angle.
  AngleRange coveringRange() const;
  /// Two polylines (right leg first, cell data `side` 0/1) with point data frame, time,
  /// singular and side.
  vtkSmartPointer<vtkPolyData> build() const;
  std::size_t size() const { return samples_.size(); }

private:
  struct Sample {
    double thetaDeg[2];
    double zetaDeg[2];
    double time;
    int frame;
    bool singular[2];
  };
  std::vector<Sample> samples_;
};

} // namespace gaitscope::views::exporting
