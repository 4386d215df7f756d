#pragma once
/// @file viewer_state.h
/// Everything the interactive viewer knows, without a window: the walk on display, the
/// current frame, playback, display mode, singular threshold, walking direction, the
/// selection under the cursor, the editable parameters and the message line. Keys and picks
/// in the window only call these methods, so unit tests drive the viewer through them.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "gaitscope/params/numeric_key.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/solver/frame.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/sweep/atlas_table.h"
#include "gaitscope_viewer/viewer_keys.h"
#include "gaitscope_viewer/viewer_timeline.h"
#include "gaitscope_views/view_options.h"

namespace gaitscope::views {

/// The parameters that can be changed while the viewer runs (sliders).
enum class ViewerParameter { ThetaMax, StepLength, LeanC1, LeanC2 };

/// How a parameter is offered: its configuration key, label and slider range. The range is
/// a convenience for the slider (cut to the key's allowed range), not the validity range
/// (GaitModel decides that).
struct ViewerParameterInfo {
  ViewerParameter parameter;
  params::NumericKey key; ///< configuration key, as in the JSON file and --set
  const char* label;      ///< slider title
  double sliderMin, sliderMax;
};
/// The four editable parameters, in slider order.
const std::array<ViewerParameterInfo, 4>& viewerParameters();

/// What the viewer inspects besides the current frame.
struct ViewerSelection {
  enum class Kind { None, Joint, DetJField, Workspace, AtlasCell };
  Kind kind = Kind::None;
  solver::Joint joint = solver::Joint::Pelvis; ///< Kind::Joint
  double thetaDeg = 0.0; ///< Kind::DetJField: hip angle under the cursor, degrees
  double zetaDeg = 0.0;  ///< Kind::DetJField: knee flexion under the cursor, degrees
  double forward = 0.0;  ///< Kind::Workspace: foot position relative to the hip, metres
  double up = 0.0;
  std::int64_t atlasCell = -1; ///< Kind::AtlasCell: the cell under the cursor
};

/// What a key asks the window to do besides redrawing.
enum class KeyResult {
  Ignored,     ///< not a viewer key
  Handled,     ///< state changed (or a message was set): redraw
  Screenshot,  ///< save a PNG of the window
  ResetCamera, ///< restore the skeleton camera's zoom
  Quit,        ///< close the window
};

/// The viewer's state. Frames are owned here; views hold spans into frames(), so rebuild
/// them whenever walkRevision() changes.
class ViewerState {
public:
  /// Runs the configured walk of `model`; an endless one then walks on as it plays (a
  /// moving window of the last WalkTimeline::kWindowCycles cycles is kept). Throws
  /// ReachLostError like simulateWalk.
  explicit ViewerState(const solver::GaitModel& model,
                       WalkLength length = WalkLength::ConfiguredCycles);
  ~ViewerState();

  // --- the walk ---------------------------------------------------------------------------
  const solver::GaitModel& model() const;
  std::span<const solver::FrameData> frames() const;
  int frameCount() const;
  /// True when the walk goes on for ever (frames() is then a moving window).
  bool endless() const;
  /// Frame number (FrameData::frame) of frames()[0].
  int firstFrameNumber() const;
  /// The time slider's caption: what the frames on the slider are.
  std::string timeRangeText() const;
  /// Increases whenever frames() is replaced or moved (reversal, walking on, an endless
  /// walk growing, a parameter change): views must take the new frames.
  std::uint64_t walkRevision() const { return revision_; }
  /// Increases when the model changes (a parameter edit): views must be rebuilt.
  std::uint64_t modelRevision() const { return modelRevision_; }

  // --- time -------------------------------------------------------------------------------
  int frame() const { return frame_; }
  const solver::FrameData& currentFrame() const;
  /// Moves to `index`, clamped to the walk. Returns true when the frame changed.
  bool setFrame(int index);
  bool playing() const { return playing_; }
  /// Space: play/pause; at the last frame, play restarts from frame 0.
  void togglePlaying();
  void setPlaying(bool playing); ///< e.g. paused while the time slider is dragged
  /// Playback speed, a multiple of real time (frames advance at 1/dt per second × speed).
  double speed() const { return speed_; }
  void faster(); ///< doubles the speed, up to 8×
  void slower(); ///< halves the speed, down to 1/16×
  /// Advances playback by `seconds` of wall time; true when the frame changed. An endless
  /// walk grows ahead of playback (and drops its oldest frames: frame() keeps pointing at the
  /// same frame); the configured walk pauses at its last frame (arrows walk on, space
  /// replays).
  bool tick(double seconds);
  void stepForward(); ///< '.': one frame on (pauses first)
  void stepBack();    ///< ',': one frame back (pauses first)
  /// ']' / '[': next / previous frame where a knee enters the singular band (current
  /// threshold). Selects the entering leg's knee. False (with a message) when there is none.
  bool jumpToNextBandEntry();
  bool jumpToPreviousBandEntry();
  /// Chart click: the frame of `cycle` nearest to `percent`. False when not in the walk.
  bool setFrameAtCyclePercent(int cycle, double percent);

  // --- look -------------------------------------------------------------------------------
  DisplayMode displayMode() const { return mode_; }
  void toggleStick(); ///< F1: stick figure; again: full
  void toggleLegs();  ///< F2: legs only; again: full
  double singularThreshold() const { return threshold_; }
  /// '+' / '-': the threshold in steps of kThresholdStep within
  /// [kThresholdStep, kMaxThreshold]. Only the views follow: the solver's IK branch (in the
  /// readout) was chosen with the configured threshold.
  void raiseThreshold();
  void lowerThreshold();
  static constexpr double kThresholdStep = 0.01;
  static constexpr double kMaxThreshold = 0.5; ///< the validation limit of singular_threshold
  bool helpVisible() const { return help_; }
  void toggleHelp();
  /// 'n': the chart in its normative mode (the right leg's theta and zeta over its own gait
  /// cycle against normative data) or back to the gait cycle chart.
  bool normativeChart() const { return normative_; }
  void toggleNormativeChart();

  // --- walking direction ------------------------------------------------------------------
  /// +1 / −1: the direction the figure walks in (or will, once a stop or turn is over).
  int direction() const;
  /// True while a requested reversal waits for the next double stance.
  bool reversalPending() const;
  /// Arrow keys: walk toward `direction` (+1 right, −1 left) from the current frame. The
  /// opposite arrow stops the figure, turns it 180° and walks it back; the same arrow again
  /// before the stop begins cancels; at the end of the walk it walks on.
  void walkToward(int direction);

  // --- parameters -------------------------------------------------------------------------
  double parameter(ViewerParameter which) const;
  /// Rebuilds the parameters with one value changed, validates them (GaitModel) and, when
  /// valid, recomputes the walk (reverse requests are dropped; the frame index is kept,
  /// clamped). When invalid, the walk stays and message() shows the validation issues.
  /// Returns true when the change was accepted.
  bool setParameter(ViewerParameter which, double value);

  // --- atlas ------------------------------------------------------------------------------
  /// Shows an atlas beside the walk, coloured by `metric` (AtlasUsageError when unknown).
  void attachAtlas(std::shared_ptr<const sweep::AtlasTable> atlas, std::string_view metric);
  /// The attached atlas and its metric, or null.
  const sweep::AtlasTable* atlas() const { return atlas_.get(); }
  const sweep::AtlasMetric* atlasMetric() const { return atlasMetric_ ? &*atlasMetric_ : nullptr; }
  /// Click on a cell: a feasible cell's parameters (the atlas's base with the cell's values)
  /// replace the walk, which restarts from frame 0 and plays as long as the walk it replaces
  /// (an endless walk stays endless, a bounded one keeps its cycles; an atlas that sweeps
  /// `cycles` gives the cell's); an infeasible cell, or one whose walk stops, leaves the walk
  /// alone with the reason in message(). Returns true when the walk was replaced.
  bool loadAtlasCell(std::int64_t cell);

  // --- inspection -------------------------------------------------------------------------
  const ViewerSelection& selection() const { return selection_; }
  void selectJoint(solver::Joint joint);
  void selectDetJPoint(double thetaDeg, double zetaDeg);
  void selectWorkspacePoint(double forward, double up);
  void selectAtlasCell(std::int64_t cell);
  void clearSelection();
  /// The inspector's text for the selection at the current frame (several lines).
  std::string inspectorText() const;
  /// One status line: play/pause, speed, mode, threshold, direction.
  std::string statusText() const;

  // --- messages and keys ------------------------------------------------------------------
  const std::string& message() const { return message_; }
  bool messageIsError() const { return messageIsError_; }
  void setMessage(std::string text, bool error = false);
  /// Dispatches a VTK/X11 key symbol ("F1", "Left", "space", "plus", "KP_Add", …) through
  /// viewerKeyBindings(); Ignored when the viewer does not bind it.
  KeyResult handleKey(std::string_view keySym);
  /// Performs one key action; what the window must do besides redrawing.
  KeyResult apply(ViewerAction action);
  bool quitRequested() const { return quit_; }

private:
  void replaceWalk();
  /// "325 frames", or "walking on from frame N" for an endless walk (whose frame count is
  /// only its window).
  std::string lengthText() const;
  /// Endless: grows the walk so that it reaches past `index`; returns the frames dropped.
  int growPast(int index);
  std::unique_ptr<WalkTimeline> timeline_;
  std::uint64_t revision_ = 0;
  std::uint64_t modelRevision_ = 0;
  int frame_ = 0;
  bool playing_ = true;
  double speed_ = 1.0;
  double pendingSeconds_ = 0.0;
  DisplayMode mode_ = DisplayMode::Full;
  double threshold_ = 0.1;
  bool help_ = false;
  bool normative_ = false;
  bool quit_ = false;
  ViewerSelection selection_;
  std::shared_ptr<const sweep::AtlasTable> atlas_;
  std::optional<sweep::AtlasMetric> atlasMetric_;
  std::string message_;
  bool messageIsError_ = false;
};

} // namespace gaitscope::views
