// The page: its frame and the first three sections (what was walked, spatiotemporal, MAP).
#include "gaitscope/report/report_page.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/analysis/movement_profile.h"
#include "gaitscope/io/check_report.h"
#include "gaitscope/params/keys.h"
#include "sections.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::report {
namespace {

/// One table row: the label cell, then cells as given (already HTML).
void row(std::ostream& out, std::string_view label, std::initializer_list<std::string> cells) {
  out << "<tr><th scope=\"row\">" << escapeHtml(label) << "</th>";
  for (const std::string& cell : cells)
    out << "<td>" << cell << "</td>";
  out << "</tr>\n";
}

} // namespace

void writeWalkedSection(std::ostream& out, const PageContext& page) {
  const GaitParameters& parameters = page.input.model->parameters();
  out << "<section id=\"walked\"><h2>1. What was walked</h2>\n<p>Solver <strong>"
      << escapeHtml(page.check["solver"].get<std::string>()) << "</strong>, walking <strong>"
      << escapeHtml(page.check["direction"].get<std::string>()) << "</strong>, "
      << checkNumber(page.check, "cycles") << " cycles of "
      << withUnit(checkNumber(page.check, "cycle_duration_s"), "s") << " ("
      << checkNumber(page.check, "frames") << " frames).</p>\n"
      << "<p>To walk it again:</p>\n<pre class=\"command\">" << escapeHtml(page.input.commandLine)
      << "</pre>\n";
  // The keys this walk's model reads: another model's keys have no effect on it.
  std::vector<const ConfigKey*> keys;
  for (const ConfigKey& key : configKeys())
    if (appliesTo(key, parameters.model))
      keys.push_back(&key);
  int changed = 0;
  for (const ConfigKey* key : keys)
    changed += params::formatValue(key->get(parameters)) != params::formatValue(defaultValue(*key));
  out << "<div class=\"scroll\"><table class=\"config\">\n<caption>The configuration: every key "
         "the "
      << escapeHtml(parameters.model) << " model reads (" << changed
      << " changed from the defaults, marked <span class=\"changed\">"
         "changed</span>)</caption>\n<thead><tr><th scope=\"col\">key</th><th scope=\"col\">"
         "value</th><th scope=\"col\">default</th><th scope=\"col\">unit</th></tr></thead>"
         "<tbody>\n";
  for (const ConfigKey* keyPointer : keys) {
    const ConfigKey& key = *keyPointer;
    const KeyValue value = key.get(parameters);
    const std::string text = params::formatValue(value);
    const std::string defaultText = params::formatValue(defaultValue(key));
    const bool numeric = key.kind == KeyKind::Number || key.kind == KeyKind::Integer;
    std::string cell = escapeHtml(text);
    if (numeric)
      cell = ownNumberText("config." + std::string(key.path), numericValue(key, parameters), text);
    const bool isChanged = text != defaultText;
    out << "<tr" << (isChanged ? " class=\"changed\"" : "") << "><th scope=\"row\"><code>"
        << escapeHtml(key.path) << "</code></th><td>" << cell << "</td><td>"
        << escapeHtml(defaultText) << "</td><td>" << escapeHtml(key.unit) << "</td></tr>\n";
  }
  out << "</tbody></table></div>\n</section>\n";
}

void writeSpatiotemporalSection(std::ostream& out, const PageContext& page) {
  const Json& check = page.check;
  const bool realism = !check["realism"].is_null();
  const NormativeClass* cls = page.input.referenceClass;
  out << "<section id=\"spatiotemporal\"><h2>2. Spatiotemporal parameters</h2>\n";
  if (realism)
    out << "<p>Against the <strong>"
        << escapeHtml(check["realism"]["reference_class"].get<std::string>())
        << "</strong> class of the normative data (Schwartz et al. 2008), "
        << (check["realism"]["reference_class_chosen_by"] == "name" ? "named by --reference"
                                                                    : "the nearest to this speed")
        << ". The data gives the reference's dimensionless speed and foot off; the other "
           "parameters have no reference value there.</p>\n";
  out << "<div class=\"scroll\"><table>\n<caption>Spatiotemporal parameters of the walk and of "
         "the reference class</caption>\n<thead><tr><th scope=\"col\">parameter</th><th "
         "scope=\"col\">right</th><th scope=\"col\">left</th><th scope=\"col\">reference</th>"
         "</tr></thead><tbody>\n";
  const auto both = [&](std::string_view label, const std::string& value,
                        const std::string& reference = "") {
    out << "<tr><th scope=\"row\">" << escapeHtml(label) << "</th><td colspan=\"2\">" << value
        << "</td><td>" << reference << "</td></tr>\n";
  };
  both("speed", withUnit(checkNumber(check, "speed_m_per_s"), "m/s"));
  if (realism) {
    std::string reference;
    if (cls)
      reference =
          ownNumber("report.reference.dimensionless_speed_mean", cls->dimensionlessSpeedMean,
                    "%.3f") +
          " ± " +
          ownNumber("report.reference.dimensionless_speed_sd", cls->dimensionlessSpeedSd, "%.3f");
    both("dimensionless speed", checkNumber(check, "realism.dimensionless_speed"), reference);
  }
  both("cadence", withUnit(checkNumber(check, "cadence_steps_per_min"), "steps/min"));
  both("stride length", withUnit(checkNumber(check, "stride_length_m"), "m"));
  both("cycle duration", withUnit(checkNumber(check, "cycle_duration_s"), "s"));
  if (realism) {
    row(out, "stance (foot off)",
        {withUnit(checkNumber(check, "realism.foot_off_percent_right"), "%"),
         withUnit(checkNumber(check, "realism.foot_off_percent_left"), "%"),
         withUnit(checkNumber(check, "realism.reference_foot_off_percent"), "%")});
    both("double support", withUnit(checkNumber(check, "realism.double_support_percent"), "%"));
    row(out, "complete strides",
        {checkNumber(check, "realism.strides_right"), checkNumber(check, "realism.strides_left"),
         ""});
  }
  out << "</tbody></table></div>\n";
  if (!realism)
    out << "<p class=\"note\">The normative data could not be read: no realism numbers.</p>\n";
  out << "</section>\n";
}

void writeProfileSection(std::ostream& out, const PageContext& page) {
  out << "<section id=\"profile\"><h2>3. Movement Analysis Profile</h2>\n";
  const CheckResult& result = *page.input.result;
  if (!result.realism) {
    out << "<p class=\"note\">No realism analysis (the normative data could not be read).</p>"
           "</section>\n";
    return;
  }
  out << "<p>Each bar is a Gait Variable Score: the RMS difference, over the normalised cycle, "
         "between the walk's angle and the reference mean, averaged over the leg's complete "
         "strides. The GPS is the RMS of the four. The grey mark is what a typical healthy "
         "subject scores (the RMS of the reference SD); a difference under "
      << printfValue("%.1f", kGpsMcidDeg)
      << "° is smaller than the minimal clinically important difference.</p>\n";
  if (page.input.profile)
    out << figureHtml(*page.input.profile, "profile-figure");
  out << "<div class=\"scroll\"><table>\n<caption>Gait Variable Scores and the sagittal Gait "
         "Profile Score, degrees</caption>\n<thead><tr><th scope=\"col\">variable</th><th "
         "scope=\"col\">leg</th><th scope=\"col\">score</th><th scope=\"col\">typical healthy"
         "</th></tr></thead><tbody>\n";
  for (const ProfileBar& bar : movementProfile(*result.realism).bars) {
    const std::string side = !bar.hasSide ? "both" : bar.side == Side::Right ? "right" : "left";
    out << "<tr><th scope=\"row\">" << escapeHtml(bar.label) << "</th><td>" << side << "</td><td>"
        << checkNumber(page.check, "realism." + std::string(bar.jsonKey)) << "</td><td>"
        << ownNumber("report.typical." + std::string(bar.variable) + "_deg", bar.typicalDeg, "%.2f")
        << "</td></tr>\n";
  }
  out << "</tbody></table></div>\n</section>\n";
}

void writeReportPage(std::ostream& out, const ReportInput& input) {
  if (!input.model || !input.result)
    throw std::invalid_argument("writeReportPage: the model and the check result are required");
  const PageContext page{input, io::checkJson(*input.model, *input.result)};
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<title>gaitscope gait report</title>\n<style>\n"
      << pageStyle() << "</style>\n</head>\n<body>\n<main>\n<header><h1>Gait report</h1>\n"
      << "<p class=\"verdict\">check: <strong data-key=\"passed\" data-value=\""
      << (page.check["passed"].get<bool>() ? "true\">PASS" : "false\">FAIL")
      << "</strong> · sagittal GPS "
      << (page.check["realism"].is_null()
              ? std::string("n/a")
              : checkNumber(page.check, "realism.gps_sagittal_deg") + "°")
      << " · made by gaitscope from the configuration below</p></header>\n";
  writeWalkedSection(out, page);
  writeSpatiotemporalSection(out, page);
  writeProfileSection(out, page);
  writeKinematicsSection(out, page);
  writeSingularitySection(out, page);
  writeChecksSection(out, page);
  writeAtlasSection(out, page);
  out << "</main>\n</body>\n</html>\n";
}

} // namespace gaitscope::report
