// The normative data loader: a strict CSV reader that names the file, the line and the field
// of the first thing wrong.
#include "gaitscope/analysis/normative.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

namespace gaitscope::analysis {
namespace {

// Foot off per class, from the README shipped with the data (the CSV has no events).
struct KnownFootOff {
  std::string_view className;
  double percent;
};
constexpr std::array<KnownFootOff, 5> kKnownFootOff = {
    {{"very_slow", 68.0}, {"slow", 62.0}, {"free", 59.0}, {"fast", 58.0}, {"very_fast", 56.0}}};

std::string joinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) {
    text += (text.empty() ? "" : ", ") + name;
  }
  return text;
}

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) {
      return fields;
    }
    start = comma + 1;
  }
}

/// Column positions of the fields the loader reads.
struct Columns {
  std::size_t speedClass, subjects, speedMean, speedSd, cyclePercent;
  std::array<std::size_t, kNormativeQuantityCount> mean, sd;
};

class Parser {
public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  NormativeReference parse(std::istream& in) {
    std::string line;
    if (!std::getline(in, line)) {
      fail(0, "empty input: expected a header row naming the columns");
    }
    lineNumber_ = 1;
    readHeader(stripLineEnd(line));
    while (std::getline(in, line)) {
      ++lineNumber_;
      const std::string_view text = stripLineEnd(line);
      if (trim(text).empty()) {
        continue; // a blank line (e.g. at the end) carries no row
      }
      readRow(text);
    }
    if (in.bad()) {
      fail(lineNumber_, "read error");
    }
    if (reference_.classes.empty()) {
      fail(lineNumber_, "no data rows after the header");
    }
    finishClass(lineNumber_ + 1);
    reference_.source = source_;
    return std::move(reference_);
  }

private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw NormativeDataError(source_, line, what);
  }

  static std::string_view stripLineEnd(const std::string& line) {
    std::string_view text = line;
    if (!text.empty() && text.back() == '\r') {
      text.remove_suffix(1);
    }
    return text;
  }

  void readHeader(std::string_view text) {
    header_ = {};
    std::map<std::string, std::size_t, std::less<>> positions;
    for (const auto field : splitFields(text)) {
      std::string name(field);
      if (!positions.emplace(name, header_.size()).second) {
        fail(1, "column '" + name + "' appears twice in the header");
      }
      header_.push_back(std::move(name));
    }
    const auto column = [&](const std::string& name) {
      const auto found = positions.find(name);
      if (found == positions.end()) {
        fail(1, "missing column '" + name + "' in the header");
      }
      return found->second;
    };
    columns_.speedClass = column("speed_class");
    columns_.subjects = column("subjects");
    columns_.speedMean = column("dimensionless_speed_mean");
    columns_.speedSd = column("dimensionless_speed_sd");
    columns_.cyclePercent = column("cycle_percent");
    for (std::size_t q = 0; q < kNormativeQuantityCount; ++q) {
      const std::string stem(kNormativeQuantityNames[q]);
      columns_.mean[q] = column(stem + "_mean_deg");
      columns_.sd[q] = column(stem + "_sd_deg");
    }
  }

  double number(const std::vector<std::string_view>& fields, std::size_t column) const {
    const std::string_view text = fields[column];
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(value)) {
      fail(lineNumber_,
           "column '" + header_[column] + "': '" + std::string(text) + "' is not a finite number");
    }
    return value;
  }

  double nonNegative(const std::vector<std::string_view>& fields, std::size_t column) const {
    const double value = number(fields, column);
    if (value < 0.0) {
      fail(lineNumber_, "column '" + header_[column] + "': " + std::string(fields[column]) +
                            " is negative (allowed: >= 0)");
    }
    return value;
  }

  /// A per-class value that must repeat on every row of the class.
  void sameAsClass(const std::vector<std::string_view>& fields, std::size_t column, double value,
                   double classValue) const {
    if (value != classValue) {
      fail(lineNumber_, "column '" + header_[column] + "': " + std::string(fields[column]) +
                            " differs from the class's first row (line " +
                            std::to_string(classFirstLine_) + ")");
    }
  }

  void readRow(std::string_view text) {
    const auto fields = splitFields(text);
    if (fields.size() != header_.size()) {
      fail(lineNumber_, std::to_string(fields.size()) + " fields, the header has " +
                            std::to_string(header_.size()));
    }
    const std::string name(fields[columns_.speedClass]);
    if (name.empty()) {
      fail(lineNumber_, "column 'speed_class' is empty");
    }
    if (reference_.classes.empty() || reference_.classes.back().name != name) {
      startClass(name);
    }
    NormativeClass& cls = reference_.classes.back();
    const double subjects = number(fields, columns_.subjects);
    const double speedMean = number(fields, columns_.speedMean);
    const double speedSd = nonNegative(fields, columns_.speedSd);
    if (rowsInClass_ == 0) {
      if (subjects < 1.0 || subjects != std::floor(subjects) || subjects > 1e9) {
        fail(lineNumber_, "column 'subjects': " + std::string(fields[columns_.subjects]) +
                              " is not a whole number of subjects (allowed: integer >= 1)");
      }
      if (!(speedMean > 0.0)) {
        fail(lineNumber_, "column 'dimensionless_speed_mean': " +
                              std::string(fields[columns_.speedMean]) + " (allowed: > 0)");
      }
      cls.subjects = static_cast<int>(subjects);
      cls.dimensionlessSpeedMean = speedMean;
      cls.dimensionlessSpeedSd = speedSd;
    } else {
      sameAsClass(fields, columns_.subjects, subjects, cls.subjects);
      sameAsClass(fields, columns_.speedMean, speedMean, cls.dimensionlessSpeedMean);
      sameAsClass(fields, columns_.speedSd, speedSd, cls.dimensionlessSpeedSd);
    }
    const double percent = number(fields, columns_.cyclePercent);
    if (rowsInClass_ >= kNormativeSamples) {
      fail(lineNumber_, "class '" + name + "' has more than " + std::to_string(kNormativeSamples) +
                            " rows (cycle_percent 0, 2, ..., 100; first row at line " +
                            std::to_string(classFirstLine_) + ")");
    }
    const double expected = 2.0 * static_cast<double>(rowsInClass_);
    if (percent != expected) {
      fail(lineNumber_, "column 'cycle_percent': " + std::string(fields[columns_.cyclePercent]) +
                            ", expected " + std::to_string(static_cast<int>(expected)) +
                            " (a class's rows go 0, 2, ..., 100 in order)");
    }
    for (std::size_t q = 0; q < kNormativeQuantityCount; ++q) {
      cls.curves[q].meanDeg[rowsInClass_] = number(fields, columns_.mean[q]);
      cls.curves[q].sdDeg[rowsInClass_] = nonNegative(fields, columns_.sd[q]);
    }
    ++rowsInClass_;
  }

  void startClass(const std::string& name) {
    if (!reference_.classes.empty()) {
      finishClass(lineNumber_);
    }
    if (const auto seen = firstLines_.find(name); seen != firstLines_.end()) {
      fail(lineNumber_, "class '" + name + "' appears again (its rows start at line " +
                            std::to_string(seen->second) + "; a class's rows must be contiguous)");
    }
    firstLines_.emplace(name, lineNumber_);
    classFirstLine_ = lineNumber_;
    rowsInClass_ = 0;
    NormativeClass cls;
    cls.name = name;
    for (const auto& known : kKnownFootOff) {
      if (known.className == name) {
        cls.footOffPercent = known.percent;
      }
    }
    reference_.classes.push_back(std::move(cls));
  }

  /// `line`: the line after the class's last row (where the problem shows).
  void finishClass(int line) const {
    if (rowsInClass_ != kNormativeSamples) {
      fail(line, "class '" + reference_.classes.back().name + "' has " +
                     std::to_string(rowsInClass_) + " rows from line " +
                     std::to_string(classFirstLine_) + ", expected " +
                     std::to_string(kNormativeSamples) + " (cycle_percent 0, 2, ..., 100)");
    }
  }

  std::string source_;
  std::vector<std::string> header_;
  Columns columns_{};
  NormativeReference reference_;
  std::map<std::string, int, std::less<>> firstLines_;
  int lineNumber_ = 0;
  int classFirstLine_ = 0;
  std::size_t rowsInClass_ = 0;
};

std::string describeLocation(const std::string& source, int line) {
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

} // namespace

NormativeDataError::NormativeDataError(std::string source, int line, const std::string& what)
    : std::runtime_error(describeLocation(source, line) + ": " + what), source_(std::move(source)),
      line_(line) {}

UnknownReferenceClassError::UnknownReferenceClassError(std::string name,
                                                       std::vector<std::string> known)
    : std::invalid_argument("unknown reference class '" + name + "' (allowed: " + joinNames(known) +
                            ")"),
      name_(std::move(name)), known_(std::move(known)) {}

std::array<double, kNormativeSamples> NormativeClass::thighAngleMeanDeg() const {
  std::array<double, kNormativeSamples> thigh{};
  const auto& hip = curve(NormativeQuantity::HipFlexion).meanDeg;
  const auto& pelvis = curve(NormativeQuantity::PelvicTilt).meanDeg;
  for (std::size_t k = 0; k < kNormativeSamples; ++k) {
    thigh[k] = hip[k] - pelvis[k];
  }
  return thigh;
}

const NormativeClass* NormativeReference::find(std::string_view name) const {
  for (const auto& cls : classes) {
    if (cls.name == name) {
      return &cls;
    }
  }
  return nullptr;
}

std::vector<std::string> NormativeReference::classNames() const {
  std::vector<std::string> names;
  for (const auto& cls : classes) {
    names.push_back(cls.name);
  }
  return names;
}

NormativeReference parseNormativeReference(std::istream& in, const std::string& sourceName) {
  return Parser(sourceName).parse(in);
}

NormativeReference loadNormativeReference(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw NormativeDataError(path.string(), 0, "cannot open the normative data file");
  }
  return parseNormativeReference(in, path.string());
}

double dimensionlessSpeed(double speedMetresPerSecond, double legLengthMetres) {
  return speedMetresPerSecond / std::sqrt(kGravityMetresPerS2 * legLengthMetres);
}

const NormativeClass& nearestReferenceClass(const NormativeReference& reference,
                                            double dimensionlessSpeed) {
  if (reference.classes.empty()) {
    throw std::invalid_argument("normative reference " + reference.source + " has no classes");
  }
  if (!std::isfinite(dimensionlessSpeed)) {
    throw std::invalid_argument("dimensionless speed " + std::to_string(dimensionlessSpeed) +
                                " is not a finite number (a walk that does not move?)");
  }
  // The classes in speed order (stable: equal speeds keep file order), then the first class
  // whose upper boundary, the midpoint to the next faster class, lies above the speed.
  std::vector<const NormativeClass*> bySpeed;
  bySpeed.reserve(reference.classes.size());
  for (const auto& cls : reference.classes) {
    bySpeed.push_back(&cls);
  }
  std::stable_sort(bySpeed.begin(), bySpeed.end(), [](const auto* a, const auto* b) {
    return a->dimensionlessSpeedMean < b->dimensionlessSpeedMean;
  });
  for (std::size_t i = 0; i + 1 < bySpeed.size(); ++i) {
    const double boundary =
        (bySpeed[i]->dimensionlessSpeedMean + bySpeed[i + 1]->dimensionlessSpeedMean) / 2.0;
    if (dimensionlessSpeed < boundary) {
      return *bySpeed[i];
    }
  }
  return *bySpeed.back();
}

SpeedBand referenceSpeedBand(const NormativeReference& reference, const NormativeClass& cls) {
  // Same order as nearestReferenceClass: a class with an equal speed earlier in the file is
  // the slower of the two.
  const auto before = [&](const NormativeClass& a, const NormativeClass& b) {
    return a.dimensionlessSpeedMean < b.dimensionlessSpeedMean ||
           (a.dimensionlessSpeedMean == b.dimensionlessSpeedMean && &a < &b);
  };
  const NormativeClass* slower = nullptr;
  const NormativeClass* faster = nullptr;
  for (const auto& other : reference.classes) {
    if (&other == &cls) {
      continue;
    }
    if (before(other, cls) && (!slower || before(*slower, other))) {
      slower = &other;
    }
    if (before(cls, other) && (!faster || before(other, *faster))) {
      faster = &other;
    }
  }
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  return {slower ? (slower->dimensionlessSpeedMean + cls.dimensionlessSpeedMean) / 2.0 : -kInfinity,
          faster ? (cls.dimensionlessSpeedMean + faster->dimensionlessSpeedMean) / 2.0 : kInfinity};
}

const NormativeClass& chooseReferenceClass(const NormativeReference& reference,
                                           double dimensionlessSpeed, std::string_view name) {
  if (name.empty()) {
    return nearestReferenceClass(reference, dimensionlessSpeed);
  }
  if (const NormativeClass* cls = reference.find(name)) {
    return *cls;
  }
  throw UnknownReferenceClassError(std::string(name), reference.classNames());
}

} // namespace gaitscope::analysis
