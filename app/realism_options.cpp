// The realism flags of check, fit, atlas, export and render: the library's choice of the
// normative data (io/reference_choice.h), its errors named by the flags.
#include "realism_options.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/io/reference_choice.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

std::string format(std::string_view pattern, double value) {
  if (!std::isfinite(value))
    return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, std::string(pattern).c_str(), value);
  return text;
}

/// Calls `load`, the library's normative-data errors turned into the command's.
template <class Load> auto withFlagErrors(const std::string& referenceClass, Load load) {
  try {
    return load();
  } catch (const NormativeDataError& e) {
    throw RuntimeFailure(std::string("cannot read the normative data: ") + e.what());
  } catch (const UnknownReferenceClassError& e) {
    throw UsageError("--reference '" + referenceClass + "': " + e.what());
  }
}

} // namespace

void addReferenceOption(CLI::App& command, std::string& referenceClass) {
  command
      .add_option("--reference", referenceClass,
                  "Normative speed class to compare with (very_slow, slow, free, fast, "
                  "very_fast; default: the one nearest to the walk's dimensionless speed)")
      ->type_name("CLASS");
}

NormativeReference loadReference(const std::string& referenceClass) {
  return withFlagErrors(referenceClass, [&] { return loadShippedReference(referenceClass); });
}

std::optional<NormativeReference> referenceForCheck(const std::string& referenceClass,
                                                    bool gpsLimit) {
  CheckReference choice = withFlagErrors(
      referenceClass, [&] { return chooseCheckReference(referenceClass, gpsLimit); });
  if (!choice.reference)
    std::cerr << "gaitscope: realism not reported: " << choice.whyNone << "\n";
  return std::move(choice.reference);
}

RealismReport analyseRealism(const GaitModel& model, const std::string& referenceClass) {
  return analyseWalkRealism(model, loadReference(referenceClass), referenceClass);
}

void checkMaxGps(double degrees) {
  if (!(std::isfinite(degrees) && degrees >= 0.0))
    throw UsageError("--max-gps " + format("%g", degrees) +
                     ": allowed: a number ≥ 0, the largest sagittal GPS in degrees");
}

} // namespace gaitscope::app
