// fit's before/after report (fit_report.h), read from the searched keys and the realism table.
#include "gaitscope/fit/fit_report.h"

#include <cmath>
#include <cstdio>

#include "gaitscope/analysis/realism.h"

using namespace gaitscope::analysis;

namespace gaitscope::fit {
namespace {

std::string format(const char* pattern, double value) {
  if (std::isnan(value))
    return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

void writeRow(std::ostream& out, const std::string& label, const std::string& before,
              const std::string& after) {
  char line[200];
  std::snprintf(line, sizeof line, "  %-46s %14s %14s", label.c_str(), before.c_str(),
                after.c_str());
  out << line << "\n";
}

} // namespace

void writeFitReport(std::ostream& out, const FitResult& fit, const std::vector<FitKey>& keys,
                    const std::string& referenceClass) {
  const RealismReport& before = fit.before.realism;
  const RealismReport& after = fit.after.realism;
  out << "gaitscope fit: sagittal GPS over " << keys.size() << " keys, "
      << (referenceClass.empty() ? "reference class chosen by each walk's speed"
                                 : "reference class \"" + referenceClass + "\"")
      << ", " << fit.algorithm << "\n\n";
  writeRow(out, "", "before", "after");
  for (const FitKey& key : keys) {
    const std::string path(key.key.path()), unit(key.key.unit());
    const std::string label = path + (unit.empty() ? "" : " (" + unit + ")");
    writeRow(out, label, format("%.6g", key.get(fit.start)), format("%.6g", key.get(fit.best)));
  }
  writeRow(out, "reference_class", before.referenceClass, after.referenceClass);
  for (const RealismScalar& scalar : realismScalars())
    writeRow(out, std::string(scalar.key), format("%.4g", scalar.value(before)),
             format("%.4g", scalar.value(after)));

  out << "\nSearch: " << fit.evaluations << " walks evaluated (" << fit.rejected
      << " rejected: infeasible or failing check) in " << format("%.2f", fit.wallSeconds) << " s, "
      << fit.stages.size() << (fit.stages.size() == 1 ? " stage" : " stages")
      << (fit.stages.size() == 1 ? ", from the start:\n" : ", each from the start:\n");
  for (const FitStage& stage : fit.stages) {
    out << "  against \"" << stage.referenceClass << "\""
        << (stage.withinSpeedBand ? " (within its speed band)" : "") << ": " << stage.evaluations
        << " walks in " << stage.runs << (stage.runs == 1 ? " run" : " runs") << ", best GPS "
        << (std::isnan(stage.bestGpsDeg) ? std::string("none (never reached the band)")
                                         : format("%.3f", stage.bestGpsDeg) + " deg")
        << "; stopped: " << stage.stopReason << "\n";
  }
  const double gain = 100.0 * (1.0 - after.scores.gpsDeg / before.scores.gpsDeg);
  out << "Sagittal GPS " << format("%.3f", before.scores.gpsDeg) << " -> "
      << format("%.3f", after.scores.gpsDeg) << " deg (" << format("%.1f", gain)
      << " % lower, against \"" << after.referenceClass << "\"); the fitted walk passes check.\n";
}

} // namespace gaitscope::fit
