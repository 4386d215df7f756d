#pragma once
// Pieces of the skeleton view that are computed, not updated: the ground with its step
// marks, and the torso box's pose for a frame.

#include <span>

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkSmartPointer.h>

#include "gaitscope/frame.h"

namespace gaitscope::views::detail {

/// The ground line (y = 0) over the whole walk's x extent plus 2 m each side, with a tick in
/// the leg's colour where each foot lands (the first frame of each stance).
vtkSmartPointer<vtkActor> makeGroundWithStepMarks(std::span<const FrameData> frames);

/// The torso box's pose: its local x forward (heading), y from the pelvis to the neck,
/// z to the walker's right; centred between pelvis and neck.
vtkSmartPointer<vtkMatrix4x4> torsoPose(const FrameData& frame);

} // namespace gaitscope::views::detail
