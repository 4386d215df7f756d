// Keys: a key symbol is looked up in the binding table (viewer_keys.cpp) and its action
// performed here.
#include "gaitscope_viewer/viewer_state.h"

namespace gaitscope::views {

KeyResult ViewerState::handleKey(std::string_view keySym) {
  const std::optional<ViewerAction> action = viewerKeyAction(keySym);
  return action ? apply(*action) : KeyResult::Ignored;
}

KeyResult ViewerState::apply(ViewerAction action) {
  switch (action) {
  case ViewerAction::ToggleStick:
    toggleStick();
    break;
  case ViewerAction::ToggleLegs:
    toggleLegs();
    break;
  case ViewerAction::WalkLeft:
    walkToward(-1);
    break;
  case ViewerAction::WalkRight:
    walkToward(+1);
    break;
  case ViewerAction::PlayPause:
    togglePlaying();
    break;
  case ViewerAction::StepForward:
    stepForward();
    break;
  case ViewerAction::StepBack:
    stepBack();
    break;
  case ViewerAction::NextBandEntry:
    jumpToNextBandEntry();
    break;
  case ViewerAction::PreviousBandEntry:
    jumpToPreviousBandEntry();
    break;
  case ViewerAction::RaiseThreshold:
    raiseThreshold();
    break;
  case ViewerAction::LowerThreshold:
    lowerThreshold();
    break;
  case ViewerAction::Faster:
    faster();
    break;
  case ViewerAction::Slower:
    slower();
    break;
  case ViewerAction::FirstFrame:
    playing_ = false;
    setFrame(0);
    break;
  case ViewerAction::LastFrame:
    playing_ = false;
    setFrame(timeline_->lastFrame());
    break;
  case ViewerAction::Screenshot:
    return KeyResult::Screenshot;
  case ViewerAction::ResetCamera:
    return KeyResult::ResetCamera;
  case ViewerAction::ToggleNormativeChart:
    toggleNormativeChart();
    break;
  case ViewerAction::ToggleHelp:
    toggleHelp();
    break;
  case ViewerAction::Quit:
    quit_ = true;
    return KeyResult::Quit;
  }
  return KeyResult::Handled;
}

} // namespace gaitscope::views
