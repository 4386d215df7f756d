// The report page from the library: every check number at its check --json path, the page's
// own numbers by independent derivations, self-contained, deterministic.
#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gaitscope/analysis/band_time.h"
#include "gaitscope/analysis/check.h"
#include "gaitscope/io/check_report.h"
#include "gaitscope/io/data_paths.h"
#include "gaitscope/params/keys.h"
#include "gaitscope/params/parameters.h"
#include "gaitscope/report/report_page.h"
#include "gaitscope/solver/walk.h"
#include "report_support.h"

using namespace gaitscope;
using namespace gaitscope::analysis;
using gaitscope::testing::pageNumbers;

namespace {

using Json = nlohmann::ordered_json;

struct Walked {
  solver::GaitModel model;
  NormativeReference reference;
  CheckResult result;
  BandTimeByPhase bandTime;
};

Walked walk(const params::GaitParameters& parameters) {
  Walked w{solver::GaitModel(parameters), io::loadDefaultNormativeReference(), {}, {}};
  CheckOptions options;
  options.reference = &w.reference;
  w.result = checkWalk(w.model, options);
  BandTimeAccumulator band(w.model.cycle(), parameters.timeStep);
  solver::simulateWalk(w.model, [&](const solver::FrameData& frame) { band.add(frame); });
  w.bandTime = band.perCycle(w.result.metrics.cycles);
  return w;
}

std::string page(const Walked& w, const report::ReportInput& extra = {}) {
  report::ReportInput input = extra;
  input.model = &w.model;
  input.result = &w.result;
  input.referenceClass = w.reference.find(w.result.realism->referenceClass);
  input.commandLine = "gaitscope check --json";
  input.bandTime = w.bandTime;
  std::ostringstream out;
  report::writeReportPage(out, input);
  return out.str();
}

const Json* atPath(const Json& json, const std::string& path) {
  const Json* node = &json;
  std::istringstream parts(path);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!node->is_object() || !node->contains(part))
      return nullptr;
    node = &(*node)[part];
  }
  return node;
}

void numericLeaves(const Json& json, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = json.begin(); it != json.end(); ++it) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      numericLeaves(*it, path, out);
    else if (it->is_number() || (it->is_null() && path != "error")) // error: a stop's text
      out.insert(path);
  }
}

double valueOf(const std::string& html, const std::string& key) {
  for (const auto& number : pageNumbers(html))
    if (number.key == key)
      return std::stod(number.value);
  ADD_FAILURE() << "no " << key << " in the page";
  return NAN;
}

} // namespace

TEST(ReportPage, EveryCheckNumberAtItsJsonPathAndEveryJsonNumberOnThePage) {
  const Walked w = walk({});
  const std::string html = page(w);
  const Json check = io::checkJson(w.model, w.result);
  std::set<std::string> shown;
  for (const auto& number : pageNumbers(html)) {
    if (number.key.rfind("config.", 0) == 0 || number.key.rfind("report.", 0) == 0)
      continue;
    const Json* expected = atPath(check, number.key);
    ASSERT_NE(expected, nullptr) << number.key << " is not a check --json path";
    EXPECT_EQ(Json::parse(number.value), *expected) << number.key;
    shown.insert(number.key);
  }
  std::set<std::string> leaves;
  numericLeaves(check, "", leaves);
  for (const std::string& leaf : leaves)
    EXPECT_TRUE(shown.count(leaf)) << "check --json's " << leaf << " is not on the page";
}

TEST(ReportPage, BandTimePerStateAddsUpToChecksTimePerCycle) {
  // The default walk spends time in the band; the phases of its cycle (the seed's six
  // states) must add up to check's total.
  const Walked w = walk({});
  ASSERT_EQ(w.model.cycle().count(), 6);
  const std::string html = page(w);
  for (const std::string leg : {"right", "left"}) {
    double sum = 0.0;
    for (int state = 1; state <= w.model.cycle().count(); ++state)
      sum += valueOf(html, "report.band_time." + leg + ".state_" + std::to_string(state) + "_s");
    const double total = valueOf(html, "legs." + leg + ".singular_time_per_cycle_s");
    EXPECT_GT(total, 0.0) << leg;
    EXPECT_NEAR(sum, total, 1e-12) << leg;
  }
}

TEST(ReportPage, TypicalScoresAreTheRmsOfTheReferenceSd) {
  const Walked w = walk({});
  const std::string html = page(w);
  const NormativeClass& cls = *w.reference.find(w.result.realism->referenceClass);
  const auto rms = [](const auto& values) {
    double sum = 0.0;
    for (double v : values)
      sum += v * v;
    return std::sqrt(sum / values.size());
  };
  const double thigh = rms(cls.thighAngleSdStandInDeg());
  const double knee = rms(cls.curve(NormativeQuantity::KneeFlexion).sdDeg);
  EXPECT_NEAR(valueOf(html, "report.typical.thigh_deg"), thigh, 1e-9);
  EXPECT_NEAR(valueOf(html, "report.typical.knee_deg"), knee, 1e-9);
  EXPECT_NEAR(valueOf(html, "report.typical.gps_deg"), std::sqrt((thigh * thigh + knee * knee) / 2),
              1e-9);
  EXPECT_NEAR(valueOf(html, "report.reference.dimensionless_speed_mean"),
              cls.dimensionlessSpeedMean, 0.0);
}

TEST(ReportPage, TextIsTheValueInTheMetricsFormat) {
  const Walked w = walk({});
  for (const auto& number : pageNumbers(page(w))) {
    if (number.key == "passed") { // the verdict: true or false, PASS or FAIL
      EXPECT_EQ(number.text, number.value == "true" ? "PASS" : "FAIL");
      continue;
    }
    if (number.value == "null") {
      EXPECT_EQ(number.text, "n/a") << number.key;
      continue;
    }
    const double value = std::stod(number.value), shown = std::stod(number.text);
    // The text rounds the value: within half a unit of its last digit (or its exponent's).
    const std::size_t point = number.text.find_first_of(".e");
    double unit = 1.0;
    if (point != std::string::npos && number.text[point] == '.') {
      const std::size_t end = number.text.find('e');
      const std::size_t decimals =
          (end == std::string::npos ? number.text.size() : end) - point - 1;
      unit = std::pow(10.0, -static_cast<double>(decimals));
      if (end != std::string::npos)
        unit *= std::pow(10.0, std::stod(number.text.substr(end + 1)));
    }
    EXPECT_LE(std::abs(shown - value), unit / 2 * (1 + 1e-9) + 1e-300)
        << number.key << " " << number.text;
  }
}

TEST(ReportPage, ChangedKeysAreMarkedAndConfigurationValuesAreTheParameters) {
  params::GaitParameters parameters;
  parameters.cycles = 4; // the default is 3
  const Walked w = walk(parameters);
  const std::string html = page(w);
  EXPECT_NE(html.find("(1 changed from the defaults"), std::string::npos);
  EXPECT_EQ(valueOf(html, "config.cycles"), 4.0);
  const std::size_t row = html.find("<tr class=\"changed\"><th scope=\"row\"><code>cycles</code>");
  EXPECT_NE(row, std::string::npos);
  EXPECT_EQ(html.find("<tr class=\"changed\"", row + 1), std::string::npos) << "one changed row";
}

TEST(ReportPage, TheConfigurationListsTheKeysOfTheWalksModelOnly) {
  // Another model's keys have no effect on the walk: the table has exactly the keys that
  // the key table says the walk's model reads.
  for (const std::string model : {"seed", "extended"}) {
    params::GaitParameters parameters;
    parameters.model = model;
    const std::string html = page(walk(parameters));
    EXPECT_NE(html.find("every key the " + model + " model reads"), std::string::npos) << model;
    for (const params::ConfigKey& key : params::configKeys()) {
      const bool listed =
          html.find("<code>" + std::string(key.path) + "</code></th>") != std::string::npos;
      EXPECT_EQ(listed, params::appliesTo(key, model)) << model << ": " << key.path;
    }
  }
}

TEST(ReportPage, SelfContainedAndDeterministic) {
  const Walked w = walk({});
  report::ReportInput figures;
  figures.dashboard = report::Figure{"abc", 3, 1, "alt <text>", "caption"};
  const std::string html = page(w, figures);
  EXPECT_EQ(html, page(w, figures)) << "the same input gives the same bytes";
  EXPECT_NE(html.find("src=\"data:image/png;base64,YWJj\""), std::string::npos);
  EXPECT_NE(html.find("alt=\"alt &lt;text&gt;\""), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http:"), std::string::npos);
  EXPECT_EQ(html.find("https:"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("url("), std::string::npos);
  for (const char* id :
       {"walked", "spatiotemporal", "profile", "kinematics", "singularities", "checks"})
    EXPECT_NE(html.find("<section id=\"" + std::string(id) + "\">"), std::string::npos) << id;
  EXPECT_LT(html.find("id=\"walked\""), html.find("id=\"spatiotemporal\""));
  EXPECT_LT(html.find("id=\"spatiotemporal\""), html.find("id=\"profile\""));
  EXPECT_LT(html.find("id=\"profile\""), html.find("id=\"kinematics\""));
  EXPECT_LT(html.find("id=\"kinematics\""), html.find("id=\"singularities\""));
  EXPECT_LT(html.find("id=\"singularities\""), html.find("id=\"checks\""));
  EXPECT_EQ(html.find("id=\"atlas\""), std::string::npos) << "no atlas section without one";
}

TEST(ReportPage, RequiresModelAndResult) {
  std::ostringstream out;
  EXPECT_THROW(report::writeReportPage(out, {}), std::invalid_argument);
}
