// Sections 4–7 of the page (kinematics, singularities, checks, atlas) and its style sheet.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "gaitscope/analysis/metric_table.h"
#include "gaitscope/solver/cycle_phases.h"
#include "gaitscope/solver/gait_model.h"
#include "sections.h"

using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::report {
namespace {

constexpr std::array<std::string_view, 2> kSides = {"right", "left"};

} // namespace

void writeKinematicsSection(std::ostream& out, const PageContext& page) {
  out << "<section id=\"kinematics\"><h2>4. Kinematics over the gait cycle</h2>\n";
  if (!page.input.result->realism) {
    out << "<p class=\"note\">No realism analysis (the normative data could not be read).</p>"
           "</section>\n";
    return;
  }
  out << "<p>θ (the thigh from the vertical) and ζ (the knee) of each leg over its own gait "
         "cycle, from foot strike (0 %) to the next foot strike of the same foot, averaged over "
         "the complete strides, against the reference mean (dashed) and ±1 SD (band). The "
         "vertical lines mark each leg's foot off and the reference's.</p>\n";
  if (page.input.kinematics)
    out << figureHtml(*page.input.kinematics, "kinematics-figure");
  out << "<p>Peak knee flexion in swing (right leg): "
      << checkNumber(page.check, "realism.knee_peak_swing_deg") << "° at "
      << withUnit(checkNumber(page.check, "realism.knee_peak_swing_percent"), "%")
      << " of the cycle.</p>\n</section>\n";
}

void writeSingularitySection(std::ostream& out, const PageContext& page) {
  const Json& check = page.check;
  out << "<section id=\"singularities\"><h2>5. Singularities</h2>\n<p>The knee is in the "
         "singular band when |sin ζ| is below "
      << checkNumber(check, "singular_threshold")
      << ": the leg is nearly straight, the foot's Jacobian loses rank and a small foot "
         "motion asks for a large knee motion.</p>\n";
  if (page.input.dashboard) {
    out << "<p>The dashboard at ";
    if (page.input.singularEntryFrame)
      out << "frame "
          << ownNumber("report.singular_entry_frame", *page.input.singularEntryFrame, "%.0f")
          << ", the first entry into the band while walking:</p>\n";
    else
      out << "frame 0 (the walk never enters the band):</p>\n";
    out << figureHtml(*page.input.dashboard, "dashboard-figure");
  }
  // One column per phase of the model's cycle (the seed's States 1–6 of the paper).
  const std::span<const solver::GaitPhase> phases = page.input.model->cycle().phases();
  out << "<div class=\"scroll\"><table>\n<caption>Time in the singular band per walking cycle "
         "and phase of the cycle, seconds (the total is check's "
         "singular_time_per_cycle_s)</caption>\n<thead><tr><th scope=\"col\">leg</th>";
  for (const solver::GaitPhase& phase : phases)
    out << "<th scope=\"col\" title=\"" << escapeHtml(phase.name) << "\">"
        << escapeHtml(phase.label) << "</th>";
  out << "<th scope=\"col\">total</th><th scope=\"col\">entries per cycle</th></tr></thead>"
         "<tbody>\n";
  for (int side = 0; side < 2; ++side) {
    const std::string leg(kSides[side]);
    const std::vector<double>& seconds = page.input.bandTime[side];
    out << "<tr><th scope=\"row\">" << leg << "</th>";
    for (std::size_t k = 0; k < phases.size(); ++k)
      out << "<td>"
          << ownNumber("report.band_time." + leg + ".state_" + std::to_string(phases[k].number) +
                           "_s",
                       k < seconds.size() ? seconds[k] : 0.0, "%.4f")
          << "</td>";
    out << "<td>" << checkNumber(check, "legs." + leg + ".singular_time_per_cycle_s") << "</td><td>"
        << checkNumber(check, "legs." + leg + ".singular_entries_per_cycle") << "</td></tr>\n";
  }
  out << "</tbody></table></div>\n";
  out << "<div class=\"pair\">\n";
  if (page.input.detJ)
    out << figureHtml(*page.input.detJ, "detj-figure");
  if (page.input.workspace)
    out << figureHtml(*page.input.workspace, "workspace-figure");
  out << "</div>\n";
  out << "</section>\n";
}

void writeChecksSection(std::ostream& out, const PageContext& page) {
  const Json& check = page.check;
  out << "<section id=\"checks\"><h2>6. Checks</h2>\n<p>Result: <strong>"
      << (check["passed"].get<bool>() ? "PASS" : "FAIL") << "</strong>";
  if (!check["error"].is_null())
    out << " (the walk stopped early: " << escapeHtml(check["error"].get<std::string>()) << ")";
  out << ". A walk passes when it completes and each leg's slip, penetration and landing float "
         "are within the limits.</p>\n<div class=\"scroll\"><table>\n<caption>check: each "
         "leg against the limits</caption>\n<thead><tr><th scope=\"col\">metric</th><th "
         "scope=\"col\">right</th><th scope=\"col\">left</th><th scope=\"col\">limit</th><th "
         "scope=\"col\">verdict</th></tr></thead><tbody>\n";
  for (const Metric& right : checkMetrics()) {
    if (right.group != MetricGroup::Leg || right.leg != Side::Right)
      continue;
    const std::string name(right.name);
    std::string label(right.label);
    const Json& rightValue = check["legs"]["right"][name];
    const Json& leftValue = check["legs"]["left"][name];
    std::string limit, verdict;
    if (right.limit) {
      limit = checkNumber(check, "limits." + name);
      const double max = check["limits"][name].get<double>();
      verdict = rightValue.get<double>() <= max && leftValue.get<double>() <= max ? "PASS" : "FAIL";
    }
    out << "<tr" << (verdict == "FAIL" ? " class=\"fail\"" : "") << "><th scope=\"row\">"
        << escapeHtml(label) << (right.unit.empty() ? "" : " (" + escapeHtml(right.unit) + ")")
        << "</th><td>" << checkNumber(check, "legs.right." + name) << "</td><td>"
        << checkNumber(check, "legs.left." + name) << "</td><td>" << limit << "</td><td>" << verdict
        << "</td></tr>\n";
  }
  out << "</tbody></table></div>\n<p>Largest IK residual (any foot, any frame): "
      << withUnit(checkNumber(check, "max_ik_residual_m"), "m") << ".</p>\n</section>\n";
}

void writeAtlasSection(std::ostream& out, const PageContext& page) {
  if (!page.input.atlas)
    return;
  const AtlasSection& atlas = *page.input.atlas;
  out << "<section id=\"atlas\"><h2>7. Atlas</h2>\n<p>The atlas folder <code>"
      << escapeHtml(atlas.folder) << "</code>: " << escapeHtml(atlas.summary)
      << " The ring marks this walk's parameters.</p>\n"
      << figureHtml(atlas.heatMap, "atlas-figure") << "</section>\n";
}

const char* pageStyle() {
  return R"css(:root { color-scheme: light; }
body { margin: 0; font-family: "DejaVu Sans", Verdana, sans-serif; color: #1a1a1a;
  background: #fff; line-height: 1.45; }
main { max-width: 60rem; margin: 0 auto; padding: 1rem; }
h1 { font-size: 1.7rem; margin: 0.2rem 0; }
h2 { font-size: 1.3rem; border-bottom: 2px solid #2a5d8f; padding-bottom: 0.2rem;
  margin-top: 2rem; }
.verdict { color: #444; }
table { border-collapse: collapse; margin: 0.6rem 0 1rem; font-size: 0.9rem; }
caption { text-align: left; font-weight: bold; padding: 0.3rem 0; caption-side: top; }
th, td { border: 1px solid #c8c8c8; padding: 0.2rem 0.5rem; text-align: left;
  vertical-align: top; }
td { font-variant-numeric: tabular-nums; }
thead th { background: #eef2f6; }
tr.changed td, tr.changed th { font-weight: bold; background: #fff6d6; }
span.changed { font-weight: bold; background: #fff6d6; }
tr.fail td { color: #a00000; }
.scroll { overflow-x: auto; }
pre.command { white-space: pre-wrap; word-break: break-all; background: #f4f4f4;
  padding: 0.5rem; border: 1px solid #ddd; font-size: 0.85rem; }
figure { margin: 1rem 0; }
figure img { display: block; max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.85rem; color: #444; margin-top: 0.3rem; }
.note { color: #7a4b00; }
.pair { display: grid; grid-template-columns: 1fr 1fr; gap: 1rem; }
@media (max-width: 40rem) { .pair { grid-template-columns: 1fr; } }
@media print {
  @page { size: A4; margin: 14mm 12mm; }
  main { max-width: none; padding: 0; }
  body { font-size: 10pt; }
  section { break-before: page; }
  section#walked { break-before: auto; }
  figure, tr { break-inside: avoid; }
  caption { break-after: avoid; }
  figure img { max-height: 120mm; width: auto; max-width: 100%; }
  .scroll { overflow: visible; }
  .pair { grid-template-columns: 1fr 1fr; }
  h2 { break-after: avoid; }
}
)css";
}

} // namespace gaitscope::report
