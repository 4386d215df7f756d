#pragma once
// The per-frame skeleton dataset of an export (frames/frame_NNNNNN.vtp): joints as points,
// bones as lines, the frame's readouts as field data. Built once, updated in place.

#include <string_view>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include "gaitscope/solver/frame.h"

namespace gaitscope::views::exporting {

/// Array names shared by the writer, the body surfaces and the tests.
namespace arrays {
inline constexpr const char* kTimeValue = "TimeValue";
inline constexpr const char* kJointId = "joint_id";
inline constexpr const char* kBoneId = "bone_id";
inline constexpr const char* kDetJ = "detJ";
inline constexpr const char* kAbsSinZeta = "abs_sin_zeta";
inline constexpr const char* kSingular = "singular";
inline constexpr const char* kJointNames = "joint_names";
inline constexpr const char* kBoneNames = "bone_names";
} // namespace arrays

/// The leg a joint belongs to, if any (hip, knee and foot of each side).
bool legOfJoint(solver::Joint joint, solver::Side& side);

/// Skeleton polydata of one frame.
class SkeletonDataset {
public:
  SkeletonDataset();
  /// Replaces points, per-joint leg readouts and field data with those of `frame`.
  void update(const solver::FrameData& frame);
  vtkPolyData* data() const { return polyData_.Get(); }

private:
  vtkNew<vtkPolyData> polyData_;
};

/// Adds the frame's field data (TimeValue, frame, state, angles in degrees, det J, flags)
/// to `target`, creating the arrays on first use and overwriting them afterwards.
void setFrameFieldData(vtkPolyData* target, const solver::FrameData& frame);

} // namespace gaitscope::views::exporting
