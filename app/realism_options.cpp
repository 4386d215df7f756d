// The realism flags of check, fit, atlas, export and render: the library's choice of the
// normative data (io/reference_choice.h), its errors named by the flags.
#include "realism_options.h"

#include <cmath>
#include <iostream>

#include "commands.h"
#include "flag_text.h"
#include "flag_values.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/io/reference_choice.h"
#include "help_texts.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::app {
namespace {

/// Calls `load`, the library's normative-data errors turned into the command's.
template <class Load> auto withFlagErrors(const std::string& referenceClass, Load load) {
  try {
    return load();
  } catch (const NormativeDataError& e) {
    throw RuntimeFailure(std::string("cannot read the normative data: ") + e.what());
  } catch (const UnknownReferenceClassError& e) {
    throw FlagError("--reference '" + referenceClass + "': " + e.what());
  }
}

} // namespace

void addReferenceOption(CLI::App& command, std::string& referenceClass) {
  static const std::string kDefault = "default: the one nearest to the walk's dimensionless speed";
  CLI::Option* option =
      command
          .add_option("--reference", referenceClass,
                      "Normative speed class to compare with (a class of the normative data, "
                      "data/normative/; " +
                          kDefault + ")")
          ->type_name("CLASS")
          ->each([](const std::string& value) {
            // Empty would mean "by speed" below: given on purpose, it is a mistake.
            if (!value.empty())
              return;
            std::string classes;
            try {
              classes = joined(loadDefaultNormativeReference().classNames(), ", ");
            } catch (const NormativeDataError&) {
              classes = "the classes of the normative data";
            }
            throw FlagError("--reference '': the class name is empty; allowed: " + classes +
                            " (or no --reference: the class nearest the walk's speed)");
          });
  // The classes are the data's: read only when help is printed.
  describeWhenHelpIsShown(option, [] {
    try {
      return "Normative speed class to compare with (" +
             joined(loadDefaultNormativeReference().classNames(), ", ") + "; " + kDefault + ")";
    } catch (const NormativeDataError&) {
      return std::string();
    }
  });
}

void addMaxGpsOption(CLI::App& command, std::optional<std::string>& text, const std::string& help) {
  command.add_option("--max-gps", text, help)->type_name("DEG");
}

std::optional<double> parseMaxGps(const std::optional<std::string>& text) {
  if (!text)
    return std::nullopt;
  const std::optional<double> degrees = parseNumber<double>(*text);
  if (!degrees || !(std::isfinite(*degrees) && *degrees >= 0.0))
    throw FlagError("--max-gps " + quoted(*text) +
                    ": allowed: a finite number ≥ 0, the largest sagittal GPS in degrees");
  return degrees;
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

} // namespace gaitscope::app
