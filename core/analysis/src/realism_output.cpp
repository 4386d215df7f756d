// The report's numbers and the normalised-cycle table, each declared once for every output.
#include <charconv>
#include <cmath>

#include "gaitscope/analysis/realism.h"

using namespace gaitscope::solver;

namespace gaitscope::analysis {
namespace {

constexpr int kRight = static_cast<int>(Side::Right);
constexpr int kLeft = static_cast<int>(Side::Left);

constexpr std::array<RealismScalar, 14> kScalars = {{
    {"dimensionless_speed", "walking speed / sqrt(g (u + L)), dimensionless",
     [](const RealismReport& r) { return r.dimensionlessSpeed; }, "", "dimensionless speed", "%.3f",
     false},
    {"gvs_thigh_right_deg", "sagittal GVS, right thigh, degrees",
     [](const RealismReport& r) { return r.scores.gvsThighDeg[kRight]; }, "deg", "GVS thigh, right",
     "%.2f", false},
    {"gvs_knee_right_deg", "sagittal GVS, right knee, degrees",
     [](const RealismReport& r) { return r.scores.gvsKneeDeg[kRight]; }, "deg", "GVS knee, right",
     "%.2f", false},
    {"gvs_thigh_left_deg", "sagittal GVS, left thigh, degrees",
     [](const RealismReport& r) { return r.scores.gvsThighDeg[kLeft]; }, "deg", "GVS thigh, left",
     "%.2f", false},
    {"gvs_knee_left_deg", "sagittal GVS, left knee, degrees",
     [](const RealismReport& r) { return r.scores.gvsKneeDeg[kLeft]; }, "deg", "GVS knee, left",
     "%.2f", false},
    {"gps_sagittal_deg", "sagittal GPS (RMS of the four GVS), degrees",
     [](const RealismReport& r) { return r.scores.gpsDeg; }, "deg", "sagittal GPS", "%.2f", false},
    {"foot_off_percent_right", "right foot off, % of its cycle",
     [](const RealismReport& r) { return r.footOffPercent(Side::Right); }, "%", "foot off, right",
     "%.1f", false},
    {"foot_off_percent_left", "left foot off, % of its cycle",
     [](const RealismReport& r) { return r.footOffPercent(Side::Left); }, "%", "foot off, left",
     "%.1f", false},
    {"double_support_percent", "double support, % of a cycle",
     [](const RealismReport& r) { return r.doubleSupportPercent(); }, "%", "double support", "%.1f",
     false},
    {"knee_peak_swing_deg", "right knee peak flexion in swing, degrees",
     [](const RealismReport& r) { return r.kneePeakSwingDeg; }, "deg",
     "peak knee flexion in swing, right", "%.1f", false},
    {"knee_peak_swing_percent", "where the right knee peaks, % of its cycle",
     [](const RealismReport& r) { return r.kneePeakSwingPercent; }, "%",
     "where the right knee peaks", "%.0f", false},
    {"reference_foot_off_percent", "the reference class's foot off, % of the cycle",
     [](const RealismReport& r) { return r.referenceFootOffPercent; }, "%", "reference foot off",
     "%.0f", false},
    {"strides_right", "complete right strides scored",
     [](const RealismReport& r) { return static_cast<double>(r.strides(Side::Right)); }, "",
     "strides scored, right", "%.0f", true},
    {"strides_left", "complete left strides scored",
     [](const RealismReport& r) { return static_cast<double>(r.strides(Side::Left)); }, "",
     "strides scored, left", "%.0f", true},
}};

struct CycleColumn {
  std::string_view name;
  const CycleCurve& (*curve)(const NormalisedCycle&);
};
constexpr std::array<CycleColumn, 8> kCycleCurves = {{
    {"thigh_right_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.thighDeg[kRight]; }},
    {"knee_right_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.kneeDeg[kRight]; }},
    {"thigh_left_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.thighDeg[kLeft]; }},
    {"knee_left_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.kneeDeg[kLeft]; }},
    {"reference_thigh_mean_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.referenceThighMeanDeg; }},
    {"reference_thigh_sd_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.referenceThighSdDeg; }},
    {"reference_knee_mean_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.referenceKneeMeanDeg; }},
    {"reference_knee_sd_deg",
     [](const NormalisedCycle& c) -> const CycleCurve& { return c.referenceKneeSdDeg; }},
}};

constexpr std::array<std::string_view, 1 + kCycleCurves.size()> kCycleColumnNames = [] {
  std::array<std::string_view, 1 + kCycleCurves.size()> names{"cycle_percent"};
  for (std::size_t i = 0; i < kCycleCurves.size(); ++i) {
    names[i + 1] = kCycleCurves[i].name;
  }
  return names;
}();

void appendNumber(std::string& out, double value) {
  if (!std::isfinite(value)) {
    return; // an empty cell: no complete stride
  }
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

} // namespace

std::span<const RealismScalar> realismScalars() {
  return kScalars;
}

std::span<const std::string_view> normalisedCycleColumns() {
  return kCycleColumnNames;
}

void writeNormalisedCycleCsv(std::ostream& out, const NormalisedCycle& cycle) {
  std::string text;
  for (std::size_t i = 0; i < kCycleColumnNames.size(); ++i) {
    text += i == 0 ? "" : ",";
    text += kCycleColumnNames[i];
  }
  text += '\n';
  for (std::size_t k = 0; k < kOutputCycleSamples; ++k) {
    text += std::to_string(k);
    for (const auto& column : kCycleCurves) {
      text += ',';
      appendNumber(text, column.curve(cycle)[k]);
    }
    text += '\n';
  }
  out << text;
}

} // namespace gaitscope::analysis
