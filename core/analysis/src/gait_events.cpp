// Gait events from the model's foot contact, one frame at a time.
#include "gaitscope/analysis/gait_events.h"

using namespace gaitscope::solver;

namespace gaitscope::analysis {
namespace {

constexpr std::array<Side, 2> kSides = {Side::Right, Side::Left};

int indexOf(Side side) {
  return static_cast<int>(side);
}

double percentOf(double time, const Stride& stride) {
  return 100.0 * (time - stride.strikeTimeSeconds) / stride.durationSeconds();
}

/// Running mean: `mean` over n − 1 values becomes the mean over n with `value`.
void addToMean(double& mean, double value, int n) {
  mean += (value - mean) / n;
}

} // namespace

const char* toString(GaitEventType type) {
  return type == GaitEventType::FootStrike ? "foot_strike" : "foot_off";
}

double GaitEventSummary::doubleSupportPercent() const {
  const int n = strides();
  if (n == 0) {
    return 0.0;
  }
  return (legs[0].doubleSupportPercent * legs[0].strides +
          legs[1].doubleSupportPercent * legs[1].strides) /
         n;
}

void GaitEventDetector::emit(GaitEventType type, Side side, int frame, double timeSeconds) {
  const GaitEvent event{type, side, frame, timeSeconds};
  eventBuffer_[eventCount_++] = event;
  const int s = indexOf(side);
  OpenStride& own = open_[s];
  OpenStride& opposite = open_[1 - s];
  if (type == GaitEventType::FootOff) {
    ++summary_.footOffs[s];
    if (own.open && !own.footOffTime) {
      own.footOffTime = timeSeconds;
      own.stride.footOffFrame = frame;
    }
    if (opposite.open && !opposite.oppositeFootOffTime) {
      opposite.oppositeFootOffTime = timeSeconds;
    }
  } else {
    ++summary_.footStrikes[s];
    if (opposite.open && !opposite.oppositeFootStrikeTime) {
      opposite.oppositeFootStrikeTime = timeSeconds;
    }
  }
}

void GaitEventDetector::startStride(Side side, const FrameData& frame) {
  OpenStride& open = open_[indexOf(side)];
  open = OpenStride{};
  // A foot strike outside the cycle (the foot put down when stopping) starts no gait cycle.
  open.open = frame.walking();
  open.stride.side = side;
  open.stride.strikeFrame = frame.frame;
  open.stride.strikeTimeSeconds = frame.time;
}

void GaitEventDetector::finishStride(Side side, const FrameData& frame) {
  OpenStride& open = open_[indexOf(side)];
  if (!open.open || !open.footOffTime || !(frame.time > open.stride.strikeTimeSeconds)) {
    return;
  }
  Stride stride = open.stride;
  stride.nextStrikeFrame = frame.frame;
  stride.nextStrikeTimeSeconds = frame.time;
  stride.footOffTimeSeconds = *open.footOffTime;
  stride.footOffPercent = percentOf(*open.footOffTime, stride);
  stride.doubleSupportPercent = 100.0 * open.doubleSupportSeconds / stride.durationSeconds();
  if (open.oppositeFootOffTime) {
    stride.oppositeFootOffPercent = percentOf(*open.oppositeFootOffTime, stride);
  }
  if (open.oppositeFootStrikeTime) {
    stride.oppositeFootStrikePercent = percentOf(*open.oppositeFootStrikeTime, stride);
  }
  completed_[completedCount_++] = stride;
  LegStrideSummary& leg = summary_.legs[indexOf(side)];
  const int n = ++leg.strides;
  addToMean(leg.footOffPercent, stride.footOffPercent, n);
  addToMean(leg.swingPercent, stride.swingPercent(), n);
  addToMean(leg.doubleSupportPercent, stride.doubleSupportPercent, n);
  addToMean(leg.durationSeconds, stride.durationSeconds(), n);
}

std::span<const GaitEvent> GaitEventDetector::addContactChange(const FrameData& frame,
                                                               std::array<bool, 2> planted) {
  const bool turnFrame = !planted[0] && !planted[1];
  if (!havePrevious_) {
    // A walk that starts mid-swing: the swing counts, its foot off was before the data.
    for (int s = 0; s < 2; ++s) {
      swingValid_[s] = !planted[s] && !turnFrame;
    }
  } else {
    if (!frame.walking()) {
      open_[0].open = open_[1].open = false; // a stop or turn breaks the strides in progress
    }
    for (const Side side : kSides) {
      const int s = indexOf(side);
      if (previousPlanted_[s] && !planted[s]) {
        swingValid_[s] = !turnFrame;
        if (!turnFrame) {
          emit(GaitEventType::FootOff, side, previousFrame_, previousTime_);
        }
      }
    }
    // The interval from the previous frame belongs to every stride already open.
    if (previousPlanted_[0] && previousPlanted_[1] && planted[0] && planted[1]) {
      for (auto& open : open_) {
        open.doubleSupportSeconds += frame.time - previousTime_;
      }
    }
    if (turnFrame) {
      swingValid_ = {false, false};
    }
    for (const Side side : kSides) {
      const int s = indexOf(side);
      if (!previousPlanted_[s] && planted[s]) {
        if (swingValid_[s]) {
          emit(GaitEventType::FootStrike, side, frame.frame, frame.time);
          finishStride(side, frame);
          startStride(side, frame);
        }
        swingValid_[s] = false;
      }
    }
  }
  havePrevious_ = true;
  previousFrame_ = frame.frame;
  previousTime_ = frame.time;
  previousPlanted_ = planted;
  return std::span<const GaitEvent>(eventBuffer_.data(), eventCount_);
}

GaitEventLog detectGaitEvents(std::span<const FrameData> frames) {
  GaitEventLog log;
  GaitEventDetector detector;
  for (const FrameData& frame : frames) {
    for (const GaitEvent& event : detector.add(frame)) {
      log.events.push_back(event);
    }
    for (const Stride& stride : detector.completedStrides()) {
      log.strides.push_back(stride);
    }
  }
  log.summary = detector.summary();
  return log;
}

} // namespace gaitscope::analysis
