#pragma once
/// @file parameters.h
/// The immutable model parameters of the walk (metres, seconds, degrees at this edge
/// because they are the user's numbers; everything inside the solver is radians).

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::params {

/// Lean of the stance leg in States 2/5: α(t) = c2·t² + c1·t + c0, measured from the
/// ground to the stance leg (90° = upright), t restarting at 0 in each stepping state.
struct LeanCoefficients {
  double c0Deg = 90.0; ///< degrees; must be 90 (the stance leg is vertical when stepping starts)
  double c1DegPerS = -40.0;   ///< degrees per second
  double c2DegPerS2 = -520.0; ///< degrees per second squared
};

/// Sizes of the upper body (metres) and the arm swing; the legs come from GaitParameters.
struct BodyDimensions {
  double hipWidth = 0.18;      ///< distance between the two hip joints
  double torsoLength = 0.52;   ///< pelvis to neck
  double torsoWidth = 0.34;    ///< torso box, lateral
  double torsoDepth = 0.20;    ///< torso box, front to back
  double shoulderWidth = 0.38; ///< distance between the shoulders
  double armLength = 0.62;     ///< shoulder to hand, straight arm
  double neckLength = 0.08;    ///< neck joint to the bottom of the head sphere
  double headRadius = 0.11;    ///< head sphere
  double armSwingGain = 0.8;   ///< arm angle = gain × the opposite thigh's angle
};

enum class WalkDirection { Right, Left }; ///< Right walks toward +x, Left toward −x.
enum class SolverMode { Corrected, Paper };

/// The words of the `model` key: the walking models built into the solver, the default
/// first. The solver's registry of variants (solver::builtInVariants) holds one variant per
/// word, in this order, and proves at compile time that both lists name the same models.
inline constexpr std::array<std::string_view, 2> kModelWords = {"seed", "extended"};

/// The keys of the extended model (`extended.*`, docs/model.md "The extended model"); the
/// seed ignores them. Percentages are of the gait cycle (stride) unless said otherwise.
struct ExtendedParameters {
  double doubleSupportPercent = 8.33;      ///< each double-support phase, % of the cycle
  double doubleSupportSpeedPercent = 32.0; ///< pelvis speed in double support, % of its mean
  double strikeKneeDeg = 7.5;              ///< leading knee at foot strike
  double loadingKneeDeg = 24.0;            ///< leading knee at the end of double support (its peak)
  double midstanceKneeDeg = 5.0;           ///< the stance knee's least flexion in single support
  double midstancePercent = 41.0;          ///< when it is least flexed, % of the cycle from strike
  double trailingKneeDeg = 16.5;           ///< the stance knee at the opposite foot strike
  double swingKneeDeg = 61.5;              ///< the swing knee's peak flexion
  double swingKneePeakPercent = 70.0;      ///< when it peaks, % of the cycle
  double swingThighPercent = 92.5;         ///< when the swing thigh reaches its landing angle, %
  double swingThighLaunch = 2.15;          ///< the swing thigh's rate at foot off / its mean rate
};

/// Every parameter of a walk. Plain data: build one, then validate it with GaitModel. The
/// configuration key of each member (JSON path, range, meaning) is in gaitscope/keys.h.
struct GaitParameters {
  /// The walking model (solver::ModelVariant) by name, one of kModelWords.
  std::string model{kModelWords[0]};
  double upperLegLength = 0.46; ///< u, thigh, metres
  double lowerLegLength = 0.45; ///< L, shank to the foot point, metres
  double thetaMaxDeg = 30.0;    ///< thigh angle reached when the leg is lifted (States 1/4)
  double stepLength = 0.65;     ///< s, stance foot to landing foot, metres
  LeanCoefficients lean;
  double timeStep = 0.01;         ///< Δt, seconds per frame
  int stepsPerState = 18;         ///< frames per state (N)
  double singularThreshold = 0.1; ///< the knee is singular when |sin ζ| < this
  double swingDthetaDeg = 1.0;    ///< States 3/6: swing thigh angle added per frame
  double swingDzetaDeg = 2.5;     ///< States 3/6: swing knee flexion added per frame
  int cycles = 3;                 ///< walking cycles (States 1–6 each), both directions together
  WalkDirection direction = WalkDirection::Right;
  std::optional<int> reverseAtCycle; ///< stop, turn 180° and walk back after this many cycles
  int turnFrames = 30;               ///< frames of the 180° turn
  SolverMode solver = SolverMode::Corrected;
  ExtendedParameters extended; ///< read by the extended model only
  BodyDimensions body;
};

/// A key and its value as text, e.g. {"lean.c2", "-520"}.
struct KeySetting {
  std::string field; ///< the configuration key, as a JSON path
  std::string value; ///< its value as text
};

/// The most frames a walk may have (frame 0 included): frame numbers are 32-bit ints.
inline constexpr long long kMaxWalkFrames = 2147483647;

/// One reason a parameter set is rejected.
struct ParameterIssue {
  std::string field;   ///< the configuration key, as a JSON path (e.g. "lean.c2")
  std::string value;   ///< the offending value as text
  std::string allowed; ///< what is allowed, with units
  std::string reason;  ///< why, in a few words
  /// The other keys whose values take part (a feasibility check involves several), with
  /// their values. `field` is the key most likely to be at fault: validation names first a
  /// key whose default value would make the check pass.
  std::vector<KeySetting> alsoInvolved;

  /// "field = value: reason (allowed: …)", or with other keys involved
  /// "field = value (with k = v, …): reason (allowed: …)".
  std::string message() const;

  /// Reorders the keys involved (`field`, then `alsoInvolved`) so that those listed in
  /// `preferred` come first, in the order of `preferred`, the others after them in their
  /// order. The app passes the keys of its --set options, the latest first, so a message
  /// names first the key the user has just changed.
  void preferKeys(const std::vector<std::string>& preferred);
};

/// Thrown when parameters fail validation; carries every issue found.
class ParameterError : public std::invalid_argument {
public:
  explicit ParameterError(std::vector<ParameterIssue> issues);
  const std::vector<ParameterIssue>& issues() const { return issues_; }

private:
  std::vector<ParameterIssue> issues_;
};

/// The issues of the keys' own ranges (the key table) and of the rules between keys that
/// hold for every walking model (reverse_at_cycle needs a cycle left). Empty when none;
/// whether the walk is feasible is the model variant's part (solver::validateParameters).
std::vector<ParameterIssue> rangeIssues(const GaitParameters& parameters);

const char* toString(WalkDirection direction);
const char* toString(SolverMode mode);

} // namespace gaitscope::params
