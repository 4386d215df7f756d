#pragma once
/// @file atlas.h
/// The parameter atlas's grid: one to six swept configuration keys, each over COUNT
/// evenly spaced values from MIN to MAX inclusive, every other key from a base
/// configuration. Cells are numbered with the first swept key varying fastest (the order of
/// atlas.csv's rows and of a VTK image's points). Plain data; see atlas_cell.h for what is
/// computed per cell and docs/atlas.md for the files.

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/params/parameters.h"

namespace gaitscope::sweep {

/// An atlas input that is not usable, named by what it is (a sweep, a metric, a slice, an
/// atlas folder), never by a command-line flag: a front end gives its own name for the
/// input to message() (the command line's --sweep, --metric, --slice, --atlas). The message
/// gives the value and says what is allowed.
class AtlasUsageError : public std::invalid_argument {
public:
  /// Which input is at fault.
  enum class Input {
    Sweep,  ///< a KEY=MIN:MAX:COUNT text, or the list of them
    Metric, ///< the name of a metric to show
    Slice,  ///< a KEY=VALUE text picking a value of a 3-D atlas's third key
    Folder, ///< an atlas folder read back
    Grid,   ///< the grid itself (axes, a stored configuration line): the detail says all
  };
  /// Stands in a detail for the input's name where the sentence names it again ("an
  /// earlier sweep"); message() puts the caller's name there.
  static constexpr char kInputName = '\x1f';

  /// `detail` follows the input's name: " 'theta=1:2:3': unknown configuration key…", or
  /// ": give 1 to 3 swept keys…" when there is no one value to show; for Grid the whole
  /// sentence. It may hold kInputName.
  AtlasUsageError(Input input, std::string detail)
      : std::invalid_argument(compose(nameOf(input), detail)), input_(input),
        detail_(std::move(detail)) {}
  Input input() const { return input_; }
  /// The message with `inputName` for the input ("--sweep 'x': …"); what() is
  /// message(nameOf(input())). Grid errors name no input: the detail alone.
  std::string message(std::string_view inputName) const {
    return compose(input_ == Input::Grid ? std::string_view() : inputName, detail_);
  }

  /// "sweep", "metric", "slice", "atlas folder", "" (Grid).
  static const char* nameOf(Input input) {
    switch (input) {
    case Input::Sweep:
      return "sweep";
    case Input::Metric:
      return "metric";
    case Input::Slice:
      return "slice";
    case Input::Folder:
      return "atlas folder";
    default:
      return "";
    }
  }

private:
  static std::string compose(std::string_view name, std::string_view detail) {
    std::string text(name);
    for (const char c : detail)
      if (c == kInputName)
        text.append(name);
      else
        text.push_back(c);
    return text;
  }
  Input input_;
  std::string detail_;
};

/// One swept configuration key.
struct SweepAxis {
  std::string key;      ///< configuration key, as a JSON path ("lean.c2")
  double minimum = 0.0; ///< first value, in the key's unit
  double maximum = 0.0; ///< last value (equal to minimum when count is 1)
  int count = 1;        ///< number of values, ≥ 1
  bool integer = false; ///< an integer key: every value is a whole number
  std::string unit;     ///< the key's unit, for labels ("degrees"); may be empty

  /// The index-th value: (minimum·(count−1−index) + maximum·index) / (count−1), computed
  /// exactly from the decimals of MIN and MAX and rounded once: exact at both ends, and the
  /// numbers a user reads in the range (0.5:0.8:4 gives 0.6 and 0.7, not 0.7000000000000001);
  /// integer keys get exact integers.
  double value(int index) const;
  /// Distance between neighbouring values; 1 when count is 1 (VTK spacing must not be 0).
  double step() const;
};

/// The swept key and range of one `KEY=MIN:MAX:COUNT` text. Throws AtlasUsageError
/// (Input::Sweep, naming the text): not KEY=MIN:MAX:COUNT, an unknown key, a key
/// that takes words, a MIN or MAX that is not a finite number, COUNT not an integer
/// 1…kMaxSweepCount, MIN > MAX, MIN = MAX with COUNT > 1, MIN < MAX with COUNT 1, or an
/// integer key whose values would not all be integers.
SweepAxis parseSweep(std::string_view text);

/// The axes of 1 to kMaxSweepAxes sweep texts, in order. Throws AtlasUsageError
/// (Input::Sweep) for any of parseSweep's reasons, no text, more than kMaxSweepAxes, a key
/// given twice or more than kMaxAtlasCells cells in total.
std::vector<SweepAxis> parseSweeps(std::span<const std::string> texts);

inline constexpr int kMaxSweepAxes = 6;
/// Keys an atlas.vti holds; atlases of more keys are a collection of 3-D blocks.
inline constexpr int kMaxImageAxes = 3;
inline constexpr int kMaxSweepCount = 1'000'000;
/// Any count a signed 64-bit cell index holds.
inline constexpr std::int64_t kMaxAtlasCells = std::numeric_limits<std::int64_t>::max();

/// Throws AtlasUsageError (Input::Sweep) when a swept key has no effect on walks of `base`'s
/// model (an `extended.*` key on a seed walk, a key only the seed model reads on an extended
/// one): every cell along that axis would be the same walk. For a new atlas (the command,
/// Python), not for one read back.
void requireSweepsOfModel(const params::GaitParameters& base, std::span<const SweepAxis> axes);

/// Per-axis value indices of a cell (0 for axes not swept).
using AtlasIndices = std::array<int, kMaxSweepAxes>;

/// The cells of an atlas: the axes and the base configuration every cell starts from.
class AtlasGrid {
public:
  /// Checks 1…kMaxSweepAxes axes, no key twice and at most kMaxAtlasCells cells
  /// (AtlasUsageError, Input::Grid).
  AtlasGrid(params::GaitParameters base, std::vector<SweepAxis> axes);

  const params::GaitParameters& base() const { return base_; }
  const std::vector<SweepAxis>& axes() const { return axes_; }
  std::int64_t cellCount() const { return cellCount_; }
  /// Points per dimension (x, y, z, then the 4th to 6th keys): the sweep counts, 1 for axes
  /// not swept.
  AtlasIndices dimensions() const { return dimensions_; }
  /// Per-axis value indices of a cell (0 for axes not swept).
  AtlasIndices indicesOf(std::int64_t cell) const;
  /// The cell at per-axis indices (each within its dimension).
  std::int64_t cellAt(const AtlasIndices& indices) const;
  /// The base configuration with every swept key set to the cell's value (not validated).
  params::GaitParameters parametersOf(std::int64_t cell) const;
  /// axes()[axis].value(index), computed once per grid.
  double value(std::size_t axis, int index) const { return values_[axis][index]; }

private:
  params::GaitParameters base_;
  std::vector<SweepAxis> axes_;
  std::vector<std::vector<double>> values_; ///< per axis, every value
  AtlasIndices dimensions_{1, 1, 1, 1, 1, 1};
  std::int64_t cellCount_ = 1;
};

/// The numeric key of a configuration as a double (for marking where parameters lie on
/// an atlas). Throws std::invalid_argument for keys that are not numbers.
double sweptValueOf(const params::GaitParameters& parameters, std::string_view key);

/// Every key of a configuration as "key=value" text, in the key table's order (stored in
/// atlas files so a cell's parameters can be rebuilt exactly), and back.
std::vector<std::string> configurationLines(const params::GaitParameters& parameters);
/// Throws AtlasUsageError (Input::Grid) naming the line when a line is not key=value of a
/// known key.
params::GaitParameters parametersFromLines(std::span<const std::string> lines);

} // namespace gaitscope::sweep
