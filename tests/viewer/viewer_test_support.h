#pragma once
// Shared by the viewer tests (header only): frame equality, and key presses and clicks sent
// through a window's interactor as a user's would arrive.
#include <array>
#include <cstddef>

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include "gaitscope/solver/frame.h"

namespace gaitscope::testing {

/// The same frame, bit for bit, in what the viewer shows (number, state, heading, joints,
/// knee flexions).
inline bool sameFrame(const solver::FrameData& a, const solver::FrameData& b) {
  if (a.frame != b.frame || a.state != b.state || a.heading != b.heading)
    return false;
  for (std::size_t j = 0; j < solver::kJointCount; ++j)
    if (a.joints[j] != b.joints[j])
      return false;
  return a.legs[0].kneeFlexion == b.legs[0].kneeFlexion &&
         a.legs[1].kneeFlexion == b.legs[1].kneeFlexion;
}

/// Presses and releases the key `symbol` (a VTK key symbol, e.g. "space", "n").
inline void pressKey(vtkRenderWindowInteractor* interactor, const char* symbol) {
  interactor->SetKeyEventInformation(0, 0, 0, 0, symbol);
  interactor->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
  interactor->InvokeEvent(vtkCommand::KeyReleaseEvent, nullptr);
}

/// One mouse event at display pixel `at` (x, y from the bottom left).
inline void sendMouse(vtkRenderWindowInteractor* interactor, unsigned long event,
                      std::array<int, 2> at) {
  interactor->SetEventInformation(at[0], at[1], 0, 0);
  interactor->InvokeEvent(event, nullptr);
}

/// A left click at `at`: the pointer moves there, the button goes down and up.
inline void clickAt(vtkRenderWindowInteractor* interactor, std::array<int, 2> at) {
  for (unsigned long event : {vtkCommand::MouseMoveEvent, vtkCommand::LeftButtonPressEvent,
                              vtkCommand::LeftButtonReleaseEvent})
    sendMouse(interactor, event, at);
}

} // namespace gaitscope::testing
