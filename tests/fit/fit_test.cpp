// The fit library in process: the keys it may search (their messages and bounds), a short
// search (it only improves, stays in bounds, moves only its keys) and the before/after
// report read back against the scores it prints.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "gaitscope/fit/fit_error.h"
#include "gaitscope/fit/fit_keys.h"
#include "gaitscope/fit/fit_report.h"
#include "gaitscope/fit/fit_search.h"
#include "gaitscope/fit/walk_score.h"
#include "gaitscope/io/config.h"
#include "gaitscope/io/reference_choice.h"
#include "gaitscope/params/keys.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::fit;
using gaitscope::testing::sourcePath;
using gaitscope::testing::splitLines;

namespace {

const NormativeReference& shipped() {
  static const NormativeReference reference = gaitscope::io::loadShippedReference("");
  return reference;
}

/// The FitError of parsing `list` (fails the test when it does not throw).
FitError keysError(const std::string& list) {
  try {
    parseFitKeys(list);
  } catch (const FitError& e) {
    return e;
  }
  ADD_FAILURE() << list << ": no FitError";
  return FitError(FitError::Input::Start, "none");
}

TEST(FitKeys, TheDefaultKeysAreRealValuedWithBoundsInsideTheirRanges) {
  const std::vector<FitKey> keys = fitKeys(defaultFitKeyPaths());
  ASSERT_EQ(keys.size(), defaultFitKeyPaths().size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const FitKey& key = keys[i];
    EXPECT_EQ(key.key.path(), defaultFitKeyPaths()[i]);
    EXPECT_EQ(findConfigKey(key.key.path())->kind, KeyKind::Number);
    EXPECT_LT(key.lower, key.upper) << key.key.path();
    EXPECT_TRUE(inRange(key.key.key(), key.lower)) << key.key.path();
    EXPECT_TRUE(inRange(key.key.key(), key.upper)) << key.key.path();
    GaitParameters parameters;
    key.set(parameters, key.lower);
    EXPECT_EQ(numericValue(key.key.key(), parameters), key.lower);
    EXPECT_EQ(key.get(parameters), key.lower);
  }
}

TEST(FitKeys, BadListsAreRefusedNamingTheEntryInTheLibrarysTerms) {
  const FitError unknown = keysError("theta_maxdeg");
  EXPECT_EQ(unknown.input(), FitError::Input::Keys);
  EXPECT_EQ(unknown.detail().rfind(": \"theta_maxdeg\" is not a configuration key (allowed: ", 0),
            0u)
      << unknown.detail();
  EXPECT_NE(unknown.detail().find("did you mean \"theta_max_deg\"?"), std::string::npos);
  EXPECT_NE(keysError("cycles").detail().find("is not a real-valued key (kind: integer;"),
            std::string::npos);
  EXPECT_NE(keysError("direction").detail().find("is not a real-valued key (kind: word;"),
            std::string::npos);
  EXPECT_NE(keysError("lean.c0_deg").detail().find("is fixed"), std::string::npos);
  EXPECT_NE(keysError("lean.c2, lean.c2").detail().find("\"lean.c2\" is listed twice"),
            std::string::npos);
  EXPECT_NE(keysError("lean.c2,,step_length").detail().find("entry 2 is empty"), std::string::npos);
  for (const char* list : {"theta_maxdeg", "cycles", "lean.c0_deg", ","}) {
    const FitError error = keysError(list);
    EXPECT_EQ(std::string(error.what()), std::string("keys") + error.detail());
    EXPECT_EQ(error.detail().find("--"), std::string::npos) << error.detail();
  }
}

TEST(FitSearch, AShortSearchOnlyImprovesMovesOnlyItsKeysAndStaysInBounds) {
  GaitParameters start;
  const std::vector<FitKey> keys = parseFitKeys("theta_max_deg, lean.c2");
  FitSettings settings;
  settings.referenceClass = "free";
  settings.maxEvaluations = 25;
  const FitResult fit = fitWalk(start, keys, shipped(), settings);
  EXPECT_LE(fit.evaluations, settings.maxEvaluations);
  EXPECT_GE(fit.evaluations, 2);
  EXPECT_LE(fit.after.realism.scores.gpsDeg, fit.before.realism.scores.gpsDeg);
  // The best point is the one scored as `after`, and it passes check.
  const WalkScore rescored = scoreWalk(fit.best, shipped(), "free");
  EXPECT_TRUE(rescored.passed) << rescored.problem;
  EXPECT_EQ(rescored.realism.scores.gpsDeg, fit.after.realism.scores.gpsDeg);
  for (const FitKey& key : keys) {
    EXPECT_GE(key.get(fit.best), key.lower);
    EXPECT_LE(key.get(fit.best), key.upper);
  }
  // Every other key keeps the start's value.
  for (const ConfigKey& key : configKeys()) {
    if (key.path != "theta_max_deg" && key.path != "lean.c2") {
      EXPECT_EQ(formatValue(key.get(fit.best)), formatValue(key.get(start))) << key.path;
    }
  }
  ASSERT_EQ(fit.stages.size(), 1u);
  EXPECT_EQ(fit.stages[0].referenceClass, "free");
}

/// The numbers of a report row after its label: "  label   before   after".
std::pair<std::string, std::string> rowValues(const std::vector<std::string>& lines,
                                              const std::string& label) {
  for (const std::string& line : lines)
    if (line.rfind("  " + label + " ", 0) == 0) {
      std::istringstream fields(line.substr(2 + label.size()));
      std::string before, after;
      fields >> before >> after;
      return {before, after};
    }
  ADD_FAILURE() << "no row " << label;
  return {};
}

void expectPrinted(const std::string& text, double value, double relative,
                   const std::string& what) {
  if (std::isnan(value)) {
    EXPECT_EQ(text, "n/a") << what;
    return;
  }
  EXPECT_NEAR(std::strtod(text.c_str(), nullptr), value, relative * std::abs(value) + 1e-12)
      << what << ": " << text;
}

TEST(FitReport, TheRowsAreTheKeysAndTheRealismNumbersBeforeAndAfter) {
  // Before: the default walk; after: the shipped fitted preset; two stages.
  gaitscope::io::ConfigOptions fitted;
  fitted.configPath = sourcePath("data/presets/fitted-normal.json").string();
  FitResult fit;
  fit.start = GaitParameters{};
  fit.best = gaitscope::io::loadParameters(fitted);
  fit.before = scoreWalk(fit.start, shipped(), "");
  fit.after = scoreWalk(fit.best, shipped(), "");
  ASSERT_TRUE(fit.before.usable() && fit.after.usable());
  fit.evaluations = 120;
  fit.rejected = 7;
  fit.algorithm = "a test's algorithm";
  fit.stages = {{"free", true, 80, 2, 5.5, "converged"},
                {"slow", true, 40, 1, std::nan(""), "spent"}};
  fit.wallSeconds = 1.25;
  const std::vector<FitKey> keys = parseFitKeys("theta_max_deg,step_length,lean.c2");

  std::ostringstream out;
  writeFitReport(out, fit, keys, "");
  const std::vector<std::string> lines = splitLines(out.str());
  ASSERT_GT(lines.size(), 5u);
  EXPECT_EQ(lines[0], "gaitscope fit: sagittal GPS over 3 keys, reference class chosen by each "
                      "walk's speed, a test's algorithm");
  for (const FitKey& key : keys) {
    const std::string label =
        std::string(key.key.path()) + " (" + std::string(key.key.unit()) + ")";
    const auto [before, after] = rowValues(lines, label);
    expectPrinted(before, key.get(fit.start), 1e-5, label);
    expectPrinted(after, key.get(fit.best), 1e-5, label);
  }
  const auto classes = rowValues(lines, "reference_class");
  EXPECT_EQ(classes.first, fit.before.realism.referenceClass);
  EXPECT_EQ(classes.second, fit.after.realism.referenceClass);
  for (const RealismScalar& scalar : realismScalars()) {
    const auto [before, after] = rowValues(lines, std::string(scalar.key));
    expectPrinted(before, scalar.value(fit.before.realism), 5e-4, std::string(scalar.key));
    expectPrinted(after, scalar.value(fit.after.realism), 5e-4, std::string(scalar.key));
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("\nSearch: 120 walks evaluated (7 rejected: infeasible or failing check) in "
                      "1.25 s, 2 stages, each from the start:\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  against \"free\" (within its speed band): 80 walks in 2 runs, best GPS "
                      "5.500 deg; stopped: converged\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("best GPS none (never reached the band); stopped: spent"), std::string::npos);
  char gps[128];
  std::snprintf(gps, sizeof gps, "Sagittal GPS %.3f -> %.3f deg", fit.before.realism.scores.gpsDeg,
                fit.after.realism.scores.gpsDeg);
  EXPECT_EQ(lines.back().rfind(gps, 0), 0u) << lines.back();

  std::ostringstream named;
  writeFitReport(named, fit, keys, "free");
  EXPECT_EQ(
      splitLines(named.str())[0],
      "gaitscope fit: sagittal GPS over 3 keys, reference class \"free\", a test's algorithm");
}

} // namespace
