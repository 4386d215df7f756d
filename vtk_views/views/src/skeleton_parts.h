#pragma once
// Pieces of the skeleton view: the ground with its step marks, the foot trails, and the
// torso box's pose for a frame.

#include <array>
#include <span>

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include "gaitscope/solver/frame.h"

class vtkRenderer;

namespace gaitscope::views::detail {

/// The ground line (y = 0) over the whole walk's x extent plus 2 m each side, with a tick in
/// the leg's colour where each foot lands (the first frame of each stance).
vtkSmartPointer<vtkActor> makeGroundWithStepMarks(std::span<const solver::FrameData> frames);

/// Each foot's path (a lighter shade of the leg colour) up to the current frame.
class FootTrails {
public:
  explicit FootTrails(vtkRenderer* renderer);
  ~FootTrails();
  void setFrames(std::span<const solver::FrameData> frames);
  /// The paths through frame `current` (nothing before frame 1 or when not `visible`).
  void show(int current, bool visible);
  /// Points in the drawn path of `side`.
  int pointCount(solver::Side side) const;

private:
  std::array<vtkSmartPointer<vtkPolyData>, 2> data_;
  std::array<vtkSmartPointer<vtkActor>, 2> actors_;
};

/// The torso box's pose: its local x forward (heading), y from the pelvis to the neck,
/// z to the walker's right; centred between pelvis and neck.
vtkSmartPointer<vtkMatrix4x4> torsoPose(const solver::FrameData& frame);

} // namespace gaitscope::views::detail
