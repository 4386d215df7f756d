#pragma once
// The per-frame body surfaces of an export (body/frame_NNNNNN.vtp): limbs as capped tubes,
// the torso as a box, the head as a sphere, so ParaView shows a figure and not just lines.
// The topology is fixed; each frame only moves the points and updates det J.

#include <vector>

#include <vtkNew.h>
#include <vtkPolyData.h>

#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"

namespace gaitscope::views::exporting {

/// Body surface ids (cell data `part_id`): 0–11 are the tubes of kBones, then these.
inline constexpr int kTorsoPartId = static_cast<int>(solver::kBoneCount);
inline constexpr int kHeadPartId = kTorsoPartId + 1;

/// Tube radius of a bone, metres (0 for the spine, which the torso box replaces).
double boneTubeRadius(std::size_t bone);

class BodySurfaces {
public:
  explicit BodySurfaces(const params::BodyDimensions& body);
  void update(const solver::FrameData& frame);
  vtkPolyData* data() const { return polyData_.Get(); }

private:
  struct Tube {
    std::size_t bone;
    vtkIdType firstPoint;
  };
  params::BodyDimensions body_;
  std::vector<Tube> tubes_;
  vtkIdType torsoFirstPoint_ = 0;
  vtkIdType headFirstPoint_ = 0;
  std::vector<double> unitSphere_; ///< xyz of the head sphere's points, radius 1
  vtkNew<vtkPolyData> polyData_;
};

} // namespace gaitscope::views::exporting
