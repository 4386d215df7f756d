#include "gaitscope_viewer/viewer_state.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::views {
namespace {

constexpr double kMinSpeed = 1.0 / 16.0, kMaxSpeed = 8.0;

std::string format(const char* pattern, auto... values) {
  char text[512];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

const ViewerParameterInfo& info(ViewerParameter which) {
  return viewerParameters()[static_cast<std::size_t>(which)];
}

} // namespace

const std::array<ViewerParameterInfo, 4>& viewerParameters() {
  const auto slider = [](ViewerParameter parameter, std::string_view path, const char* label,
                         NumericBounds preferred) {
    const NumericKey key = NumericKey::at(path);
    const NumericBounds range = key.boundsWithin(preferred);
    return ViewerParameterInfo{parameter, key, label, range.lower, range.upper};
  };
  static const std::array<ViewerParameterInfo, 4> table{{
      slider(ViewerParameter::ThetaMax, "theta_max_deg", "\xce\xb8max (deg)", {5.0, 60.0}),
      slider(ViewerParameter::StepLength, "step_length", "step length (m)", {0.2, 1.2}),
      slider(ViewerParameter::LeanC1, "lean.c1", "\xce\xb1 c1 (deg/s)", {-300.0, 300.0}),
      slider(ViewerParameter::LeanC2, "lean.c2", "\xce\xb1 c2 (deg/s\xc2\xb2)", {-2000.0, 500.0}),
  }};
  return table;
}

ViewerState::ViewerState(const GaitModel& model, WalkLength length)
    : timeline_(std::make_unique<WalkTimeline>(model, length)),
      threshold_(model.singularThreshold()) {}

ViewerState::~ViewerState() = default;

const GaitModel& ViewerState::model() const {
  return timeline_->model();
}
std::span<const FrameData> ViewerState::frames() const {
  return timeline_->frames();
}
int ViewerState::frameCount() const {
  return timeline_->frameCount();
}
bool ViewerState::endless() const {
  return timeline_->endless();
}
int ViewerState::firstFrameNumber() const {
  return timeline_->firstFrameNumber();
}

std::string ViewerState::timeRangeText() const {
  if (!endless())
    return "time (frame)";
  return format("time (frame): walking on, the last %d cycles are kept",
                WalkTimeline::kWindowCycles);
}

int ViewerState::growPast(int index) {
  const int before = frameCount();
  int dropped = 0;
  try {
    dropped = timeline_->extendPast(index);
  } catch (const ReachLostError& e) {
    playing_ = false;
    setMessage(std::string("the walk cannot go on: ") + e.what(), true);
    return 0;
  }
  if (dropped > 0 || frameCount() != before) {
    frame_ = std::max(0, frame_ - dropped); // the same frame, at its new index
    ++revision_;
  }
  return dropped;
}
const FrameData& ViewerState::currentFrame() const {
  return frames()[static_cast<std::size_t>(frame_)];
}

bool ViewerState::setFrame(int index) {
  const int clamped = std::clamp(index, 0, timeline_->lastFrame());
  const bool changed = clamped != frame_;
  frame_ = clamped;
  return changed;
}

void ViewerState::togglePlaying() {
  if (!playing_ && frame_ == timeline_->lastFrame() && !endless())
    frame_ = 0; // replay
  playing_ = !playing_;
  pendingSeconds_ = 0.0;
  setMessage(playing_ ? "playing" : "paused");
}

void ViewerState::setPlaying(bool playing) {
  playing_ = playing;
  pendingSeconds_ = 0.0;
}

void ViewerState::faster() {
  speed_ = std::min(kMaxSpeed, speed_ * 2.0);
  setMessage(format("speed %gx real time", speed_));
}

void ViewerState::slower() {
  speed_ = std::max(kMinSpeed, speed_ / 2.0);
  setMessage(format("speed %gx real time", speed_));
}

bool ViewerState::tick(double seconds) {
  if (!playing_ || !(seconds > 0.0))
    return false;
  pendingSeconds_ += seconds * speed_;
  const double dt = model().parameters().timeStep;
  const auto steps = static_cast<long long>(std::floor(pendingSeconds_ / dt + 1e-9));
  if (steps <= 0)
    return false;
  pendingSeconds_ = std::max(0.0, pendingSeconds_ - static_cast<double>(steps) * dt);
  long long target = frame_ + steps;
  if (endless()) // grow ahead; the indices move down by the frames dropped
    target -= growPast(static_cast<int>(std::min<long long>(target, WalkTimeline::kMaxFrames)));
  target = std::min<long long>(target, timeline_->lastFrame());
  const bool changed = setFrame(static_cast<int>(target));
  if (frame_ == timeline_->lastFrame() && !endless()) {
    playing_ = false;
    pendingSeconds_ = 0.0;
    setMessage("end of the walk: Left/Right walks on, space replays from the start");
  }
  return changed;
}

void ViewerState::stepForward() {
  playing_ = false;
  if (endless())
    growPast(frame_ + 1);
  setFrame(frame_ + 1);
}

void ViewerState::stepBack() {
  playing_ = false;
  setFrame(frame_ - 1);
}

bool ViewerState::jumpToNextBandEntry() {
  for (const auto& entry : timeline_->singularBandEntries(threshold_))
    if (entry.frame > frame_) {
      playing_ = false;
      setFrame(entry.frame);
      selectJoint(entry.side == Side::Right ? Joint::KneeR : Joint::KneeL);
      setMessage(format("frame %d: the %s knee enters the singular band", currentFrame().frame,
                        entry.side == Side::Right ? "right" : "left"));
      return true;
    }
  setMessage(format("no entry into the singular band (|sin \xce\xb6| < %.2f) after frame %d",
                    threshold_, currentFrame().frame));
  return false;
}

bool ViewerState::jumpToPreviousBandEntry() {
  const auto entries = timeline_->singularBandEntries(threshold_);
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->frame < frame_) {
      playing_ = false;
      setFrame(it->frame);
      selectJoint(it->side == Side::Right ? Joint::KneeR : Joint::KneeL);
      setMessage(format("frame %d: the %s knee enters the singular band", currentFrame().frame,
                        it->side == Side::Right ? "right" : "left"));
      return true;
    }
  setMessage(format("no entry into the singular band (|sin \xce\xb6| < %.2f) before frame %d",
                    threshold_, currentFrame().frame));
  return false;
}

bool ViewerState::setFrameAtCyclePercent(int cycle, double percent) {
  const auto index = timeline_->frameAtCyclePercent(cycle, percent);
  if (!index)
    return false;
  playing_ = false;
  setFrame(*index);
  return true;
}

void ViewerState::toggleStick() {
  mode_ = mode_ == DisplayMode::Stick ? DisplayMode::Full : DisplayMode::Stick;
  setMessage(std::string("display: ") + toString(mode_));
}

void ViewerState::toggleLegs() {
  mode_ = mode_ == DisplayMode::Legs ? DisplayMode::Full : DisplayMode::Legs;
  setMessage(std::string("display: ") + toString(mode_));
}

void ViewerState::raiseThreshold() {
  const double steps = std::round(threshold_ / kThresholdStep) + 1.0;
  threshold_ = std::min(kMaxThreshold, steps * kThresholdStep);
  setMessage(format("singular threshold: |sin \xce\xb6| < %.2f", threshold_));
}

void ViewerState::lowerThreshold() {
  const double steps = std::round(threshold_ / kThresholdStep) - 1.0;
  threshold_ = std::max(kThresholdStep, steps * kThresholdStep);
  setMessage(format("singular threshold: |sin \xce\xb6| < %.2f", threshold_));
}

void ViewerState::toggleHelp() {
  help_ = !help_;
}

void ViewerState::toggleNormativeChart() {
  normative_ = !normative_;
  setMessage(normative_ ? "chart: normative mode (right leg over its gait cycle against "
                          "normative data; n: back to the gait cycle chart)"
                        : "chart: gait cycle (States 1-6)");
}

int ViewerState::direction() const {
  return timeline_->committedDirection(frame_);
}

bool ViewerState::reversalPending() const {
  return timeline_->reversalPending(frame_);
}

void ViewerState::walkToward(int direction) {
  const char* name = direction > 0 ? "right (+x)" : "left (-x)";
  try {
    switch (timeline_->walkToward(frame_, direction)) {
    case WalkTimeline::Outcome::Unchanged:
      setMessage(std::string("already walking ") + name);
      return;
    case WalkTimeline::Outcome::Reversing:
      setMessage(std::string("turning around: stop at the next double stance, turn 180") +
                 "\xc2\xb0" + ", walk " + name);
      break;
    case WalkTimeline::Outcome::Cancelled:
      setMessage(std::string("keeps walking ") + name + " (reversal cancelled)");
      break;
    case WalkTimeline::Outcome::Extended:
      setMessage(std::string("walking on ") + name);
      playing_ = true;
      break;
    }
  } catch (const ReachLostError& e) {
    setMessage(std::string("cannot turn: ") + e.what(), true);
    return;
  }
  replaceWalk();
}

double ViewerState::parameter(ViewerParameter which) const {
  return info(which).key.get(model().parameters());
}

bool ViewerState::setParameter(ViewerParameter which, double value) {
  GaitParameters candidate = model().parameters();
  const std::string key(info(which).key.path());
  info(which).key.set(candidate, value);
  try {
    // The same walking model (variant) with the new value.
    const GaitModel changed = model().withParameters(candidate);
    auto timeline = std::make_unique<WalkTimeline>(changed, timeline_->length());
    timeline_ = std::move(timeline);
    ++modelRevision_;
  } catch (const ParameterError& e) {
    std::string text = format("%s = %g rejected, the walk is unchanged:", key.c_str(), value);
    for (const ParameterIssue& issue : e.issues())
      text += "\n  " + issue.message();
    setMessage(text, true);
    return false;
  } catch (const ReachLostError& e) {
    setMessage(format("%s = %g: the walk loses reach (%s); the walk is unchanged", key.c_str(),
                      value, e.what()),
               true);
    return false;
  }
  replaceWalk();
  setMessage(format("%s = %g: walk recomputed (%s)", key.c_str(), value, lengthText().c_str()));
  return true;
}

std::string ViewerState::lengthText() const {
  if (endless())
    return format("walking on from frame %d", currentFrame().frame);
  return format("%d frames", frameCount());
}

void ViewerState::replaceWalk() {
  ++revision_;
  setFrame(frame_);
}

void ViewerState::selectJoint(Joint joint) {
  selection_ = {};
  selection_.kind = ViewerSelection::Kind::Joint;
  selection_.joint = joint;
}

void ViewerState::selectDetJPoint(double thetaDeg, double zetaDeg) {
  selection_ = {};
  selection_.kind = ViewerSelection::Kind::DetJField;
  selection_.thetaDeg = thetaDeg;
  selection_.zetaDeg = zetaDeg;
}

void ViewerState::selectWorkspacePoint(double forward, double up) {
  selection_ = {};
  selection_.kind = ViewerSelection::Kind::Workspace;
  selection_.forward = forward;
  selection_.up = up;
}

void ViewerState::clearSelection() {
  selection_ = {};
}

void ViewerState::setMessage(std::string text, bool error) {
  message_ = std::move(text);
  messageIsError_ = error;
}

std::string ViewerState::statusText() const {
  const FrameData& f = currentFrame();
  std::string text = format("%s %gx | %s | walking %s", playing_ ? "PLAYING" : "PAUSED", speed_,
                            toString(mode_), direction() > 0 ? "+x" : "-x");
  if (reversalPending())
    text += ", turning at the next double stance";
  else if (!f.walking() && f.frame > 0)
    text += " (stop / turn)";
  return text;
}

} // namespace gaitscope::views
