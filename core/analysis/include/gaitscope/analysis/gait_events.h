#pragma once
/// @file gait_events.h
/// Gait events of a walk from the model's own foot contact (LegFrame::stance), detected
/// while the frames stream in (flat memory), and the strides they delimit.
///
/// - Foot strike: the first frame a foot is planted after a swing.
/// - Foot off: the last planted frame before the foot lifts (known one frame later).
/// - Stride of a leg: from its foot strike to its next foot strike, both frames included.
///   Percentages are of the stride's duration, from the frames' times.
/// - A frame with neither foot planted is the model's turn (the feet pivot by design; the
///   model has no flight phase): no event is reported on entering or leaving it, and a foot
///   planted after it has not ended a swing.
/// - A stride containing a frame outside the gait cycle (FrameData::walking() false: a stop,
///   the turn, the rest before walking on) is not a gait cycle of the walk and is not
///   counted.
///
/// The solver publishes its own foot strikes and foot offs (LegFrame::footStrike, footOff);
/// from contact alone the detector finds the same ones, except the first landing after a
/// turn (the feet pivot during the turn, so contact cannot tell the swing that follows it).

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "gaitscope/solver/frame.h"

namespace gaitscope::analysis {

enum class GaitEventType { FootStrike, FootOff };
const char* toString(GaitEventType type); ///< "foot_strike", "foot_off"

/// One event: a frame of the walk.
struct GaitEvent {
  GaitEventType type = GaitEventType::FootStrike;
  solver::Side side = solver::Side::Right;
  int frame = 0;
  double timeSeconds = 0.0;
};

/// One complete stride of one leg (foot strike to the next foot strike of that leg).
struct Stride {
  solver::Side side = solver::Side::Right;
  int strikeFrame = 0;
  int footOffFrame = 0;
  int nextStrikeFrame = 0;
  double strikeTimeSeconds = 0.0;
  double footOffTimeSeconds = 0.0;
  double nextStrikeTimeSeconds = 0.0;
  double footOffPercent = 0.0;       ///< = stance percent
  double doubleSupportPercent = 0.0; ///< both feet planted (initial + terminal), % of the stride
  std::optional<double> oppositeFootOffPercent;    ///< first one inside the stride
  std::optional<double> oppositeFootStrikePercent; ///< first one inside the stride

  double durationSeconds() const { return nextStrikeTimeSeconds - strikeTimeSeconds; }
  double stancePercent() const { return footOffPercent; }
  double swingPercent() const { return 100.0 - footOffPercent; }
};

/// Means over the complete strides of one leg (all zero while strides == 0).
struct LegStrideSummary {
  int strides = 0;
  double footOffPercent = 0.0; ///< = stance percent
  double swingPercent = 0.0;
  double doubleSupportPercent = 0.0;
  double durationSeconds = 0.0;
};

/// Means over the complete strides of the walk.
struct GaitEventSummary {
  std::array<LegStrideSummary, 2> legs; ///< indexed by Side
  std::array<int, 2> footStrikes{};     ///< events seen, by Side
  std::array<int, 2> footOffs{};
  /// Double support, % of a stride, over the strides of both legs (0 when there are none).
  double doubleSupportPercent() const;
  int strides() const { return legs[0].strides + legs[1].strides; }
};

/// Streaming detector: feed every frame of a walk in order; memory does not grow with it.
class GaitEventDetector {
public:
  /// Feeds the next frame. Returns the events it revealed, in time order: a foot off at the
  /// previous frame, a foot strike at this one. Valid until the next call.
  std::span<const GaitEvent> add(const solver::FrameData& frame) {
    eventCount_ = 0;
    completedCount_ = 0;
    const std::array<bool, 2> planted = {frame.legs[0].stance, frame.legs[1].stance};
    if (havePrevious_ && planted == previousPlanted_) {
      addSteadyFrame(frame, planted); // most frames: inline, no event
      return {};
    }
    return addContactChange(frame, planted);
  }
  /// The strides completed by the last add() (at most one per leg), valid until the next call.
  std::span<const Stride> completedStrides() const {
    return std::span<const Stride>(completed_.data(), completedCount_);
  }
  /// Means over the strides completed so far.
  const GaitEventSummary& summary() const { return summary_; }

private:
  struct OpenStride {
    bool open = false; ///< a foot strike started it and no frame broke it since
    Stride stride;
    std::optional<double> footOffTime;
    std::optional<double> oppositeFootOffTime;
    std::optional<double> oppositeFootStrikeTime;
    double doubleSupportSeconds = 0.0;
  };
  /// add() for a frame where no foot changes contact (after the first frame).
  void addSteadyFrame(const solver::FrameData& frame, std::array<bool, 2> planted) {
    // No event then (and a turn frame after a turn frame finds swingValid_ already false):
    // what addContactChange does in that case, in its order.
    if (!frame.walking()) {
      open_[0].open = open_[1].open = false;
    }
    if (planted[0] && planted[1]) {
      for (auto& open : open_) {
        open.doubleSupportSeconds += frame.time - previousTime_;
      }
    }
    previousFrame_ = frame.frame;
    previousTime_ = frame.time;
  }
  /// add() for the first frame and for frames where a foot's contact changes.
  std::span<const GaitEvent> addContactChange(const solver::FrameData& frame,
                                              std::array<bool, 2> planted);
  void emit(GaitEventType type, solver::Side side, int frame, double timeSeconds);
  void startStride(solver::Side side, const solver::FrameData& frame);
  void finishStride(solver::Side side, const solver::FrameData& frame);

  bool havePrevious_ = false;
  int previousFrame_ = 0;
  double previousTime_ = 0.0;
  std::array<bool, 2> previousPlanted_{};
  std::array<bool, 2> swingValid_{}; ///< unplanted since a foot off, no turn frame since
  std::array<OpenStride, 2> open_;
  std::array<GaitEvent, 4> eventBuffer_{};
  std::size_t eventCount_ = 0;
  std::array<Stride, 2> completed_{};
  std::size_t completedCount_ = 0;
  GaitEventSummary summary_;
};

/// All events and strides of a walk at once (for export and tests).
struct GaitEventLog {
  std::vector<GaitEvent> events; ///< in time order
  std::vector<Stride> strides;   ///< in order of completion
  GaitEventSummary summary;
};
GaitEventLog detectGaitEvents(std::span<const solver::FrameData> frames);

} // namespace gaitscope::analysis
