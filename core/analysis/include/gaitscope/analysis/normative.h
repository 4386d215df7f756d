#pragma once
/// @file normative.h
/// Normative gait data (mean ± SD of healthy subjects over a cycle normalised from foot
/// strike to foot strike, by speed class): the data, its loader, and the choice of the
/// reference class for a walk. The shipped data is data/normative/ (Schwartz et al. 2008);
/// its README gives the citation, the licence and the definitions.

#include <array>
#include <cstddef>
#include <filesystem>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gaitscope::analysis {

/// Samples of a normative curve: 0, 2, …, 100 % of the cycle.
inline constexpr std::size_t kNormativeSamples = 51;
/// Standard gravity used for the dimensionless speed, m/s².
inline constexpr double kGravityMetresPerS2 = 9.81;

/// The sagittal angles of the data, in the file's column order.
enum class NormativeQuantity : int { PelvicTilt, HipFlexion, KneeFlexion, AnkleDorsiflexion };
inline constexpr std::size_t kNormativeQuantityCount = 4;
/// Column stems: the file has `<name>_mean_deg` and `<name>_sd_deg` for each.
inline constexpr std::array<std::string_view, kNormativeQuantityCount> kNormativeQuantityNames = {
    "pelvic_tilt", "hip_flexion", "knee_flexion", "ankle_dorsiflexion"};

/// One angle of one class over the cycle, degrees, at 0, 2, …, 100 %.
struct NormativeCurve {
  std::array<double, kNormativeSamples> meanDeg{};
  std::array<double, kNormativeSamples> sdDeg{};
};

/// One speed class of the data (e.g. "free").
struct NormativeClass {
  std::string name;
  int subjects = 0;
  double dimensionlessSpeedMean = 0.0; ///< speed / sqrt(g · leg length), as the data gives it
  double dimensionlessSpeedSd = 0.0;
  std::array<NormativeCurve, kNormativeQuantityCount> curves; ///< indexed by NormativeQuantity
  /// Foot off, % of the cycle, when known for this class (the shipped README's numbers for
  /// its five classes; the CSV itself has no events).
  std::optional<double> footOffPercent;

  const NormativeCurve& curve(NormativeQuantity quantity) const {
    return curves[static_cast<std::size_t>(quantity)];
  }
  /// The thigh's angle from the vertical (flexion +) for a model with an upright pelvis:
  /// hip flexion − anterior pelvic tilt, degrees, at 0, 2, …, 100 %.
  std::array<double, kNormativeSamples> thighAngleMeanDeg() const;
  /// The SD band used for the thigh angle: the hip flexion SD, a stand-in (the SD of the
  /// difference is not published).
  const std::array<double, kNormativeSamples>& thighAngleSdStandInDeg() const {
    return curve(NormativeQuantity::HipFlexion).sdDeg;
  }
};

/// A normative data set: its classes in file order.
struct NormativeReference {
  std::string source; ///< where it was read from (a path, or the name given to the parser)
  std::vector<NormativeClass> classes;

  /// The class of that name, or nullptr.
  const NormativeClass* find(std::string_view name) const;
  /// The class names in file order.
  std::vector<std::string> classNames() const;
};

/// Malformed normative data: "<source>:<line>: <what is wrong>" (line 0: the file as a whole).
class NormativeDataError : public std::runtime_error {
public:
  NormativeDataError(std::string source, int line, const std::string& what);
  const std::string& source() const { return source_; }
  int line() const { return line_; }

private:
  std::string source_;
  int line_;
};

/// A reference class name that the data does not have; the message lists the classes.
class UnknownReferenceClassError : public std::invalid_argument {
public:
  UnknownReferenceClassError(std::string name, std::vector<std::string> known);
  const std::string& name() const { return name_; }
  const std::vector<std::string>& known() const { return known_; }

private:
  std::string name_;
  std::vector<std::string> known_;
};

/// Parses normative data in the format of data/normative/schwartz2008-sagittal.csv: a header
/// row naming the columns (any order), then per class 51 contiguous rows with cycle_percent
/// 0, 2, …, 100. `sourceName` names the input in error messages. Throws NormativeDataError.
NormativeReference parseNormativeReference(std::istream& in, const std::string& sourceName);
/// Reads and parses a normative data file. Throws NormativeDataError (also when the file
/// cannot be opened).
NormativeReference loadNormativeReference(const std::filesystem::path& path);

/// Walking speed divided by sqrt(g · leg length), dimensionless.
double dimensionlessSpeed(double speedMetresPerSecond, double legLengthMetres);
/// The class whose mean dimensionless speed is nearest. Between two neighbouring classes
/// (by speed) the boundary is the midpoint (a + b) / 2 of their means; a speed exactly at a
/// boundary goes to the faster class. Throws std::invalid_argument when there are no classes.
const NormativeClass& nearestReferenceClass(const NormativeReference& reference,
                                            double dimensionlessSpeed);
/// The dimensionless speeds that nearestReferenceClass assigns to `cls`: lower ≤ speed <
/// upper, the midpoints to its neighbours by speed (−∞ / +∞ for the slowest / fastest class).
/// `cls` must be one of reference.classes.
struct SpeedBand {
  double lower = 0.0;
  double upper = 0.0;
  bool contains(double dimensionlessSpeed) const {
    return dimensionlessSpeed >= lower && dimensionlessSpeed < upper;
  }
};
SpeedBand referenceSpeedBand(const NormativeReference& reference, const NormativeClass& cls);

/// The class named `name`, or the nearest by speed when `name` is empty. Throws
/// UnknownReferenceClassError for an unknown name.
const NormativeClass& chooseReferenceClass(const NormativeReference& reference,
                                           double dimensionlessSpeed, std::string_view name);

} // namespace gaitscope::analysis
