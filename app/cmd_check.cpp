// `gaitscope check [CONFIG] [--set key=value]... [--json]`: validates, runs the walk and
// prints its metrics against the limits. Exit 0 when the limits are met, 1 when not.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "gaitscope/metrics.h"
#include "gaitscope/walk.h"

namespace gaitscope::app {
namespace {

using Json = nlohmann::ordered_json;

/// The walk's frames and, when it stopped early, why.
struct CheckedRun {
  std::vector<FrameData> frames;
  std::optional<std::string> stopReason;
};

// computeMetrics needs every frame at once; beyond this the walk would not fit in memory.
constexpr int kMaxCheckedFrames = 1'000'000;

CheckedRun runWalk(const GaitModel& model) {
  const int frames = expectedFrameCount(model);
  if (frames > kMaxCheckedFrames)
    throw UsageError("check keeps every frame in memory: this walk has " + std::to_string(frames) +
                     " frames (cycles = " + std::to_string(model.parameters().cycles) +
                     "); allowed: at most " + std::to_string(kMaxCheckedFrames) +
                     " frames, lower cycles");
  CheckedRun run;
  run.frames.reserve(static_cast<std::size_t>(frames));
  try {
    simulateWalk(model, [&](const FrameData& frame) { run.frames.push_back(frame); });
  } catch (const ReachLostError& e) {
    run.stopReason = e.what();
  }
  return run;
}

bool withinLimits(const GaitMetrics& metrics, double LegMetrics::*member, double limit) {
  for (const LegMetrics& leg : metrics.legs)
    if (!(leg.*member <= limit))
      return false;
  return true;
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// One table row: label, right, left, limit, mark.
void printRow(std::ostream& out, const std::string& label, const std::string& right,
              const std::string& left, const std::string& limit = "",
              const std::string& mark = "") {
  char line[160];
  std::snprintf(line, sizeof line, "  %-36s %12s %12s %10s  %s", label.c_str(), right.c_str(),
                left.c_str(), limit.c_str(), mark.c_str());
  std::string text = line;
  text.erase(text.find_last_not_of(' ') + 1);
  out << text << "\n";
}

void printValue(std::ostream& out, const std::string& label, const std::string& value) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-36s %s", label.c_str(), value.c_str());
  out << line << "\n";
}

void printTable(std::ostream& out, const GaitModel& model, const GaitMetrics& metrics,
                const CheckedRun& run) {
  const auto& right = metrics.legs[static_cast<int>(Side::Right)];
  const auto& left = metrics.legs[static_cast<int>(Side::Left)];
  const auto sci = [](double v) { return format("%.3e", v); };
  const auto fixed = [](double v) { return format("%.4f", v); };
  const auto limitRow = [&](const std::string& label, double LegMetrics::*member, double limit) {
    printRow(out, label, sci(right.*member), sci(left.*member), format("%.1e", limit),
             withinLimits(metrics, member, limit) ? "PASS" : "FAIL");
  };
  const auto legRow = [&](const std::string& label, double LegMetrics::*member,
                          const auto& formatter) {
    printRow(out, label, formatter(right.*member), formatter(left.*member));
  };

  out << "gaitscope check: solver " << toString(model.parameters().solver) << ", walking "
      << toString(model.parameters().direction) << "\n\nWalk";
  if (run.stopReason)
    out << " (stopped early: the numbers cover only the " << run.frames.size()
        << " frames computed before it stopped)";
  out << "\n";
  printValue(out, "frames", std::to_string(metrics.frames));
  printValue(out, "cycles", std::to_string(metrics.cycles));
  printValue(out, "cycle duration", format("%.3f s", metrics.cycleDuration));
  printValue(out, "stride length", format("%.4f m", metrics.strideLength));
  printValue(out, "cadence", format("%.1f steps/min", metrics.cadence));
  printValue(out, "speed", format("%.3f m/s", metrics.speed));
  printValue(out, "max IK residual", format("%.3e m", metrics.maxIkResidual));

  out << "\nPer leg\n";
  printRow(out, "", "right", "left", "limit");
  limitRow("max stance slip (m)", &LegMetrics::maxStanceSlip, kMaxStanceSlip);
  limitRow("max ground penetration (m)", &LegMetrics::maxPenetration, kMaxGroundPenetration);
  limitRow("max landing float (m)", &LegMetrics::maxLandingFloat, kMaxLandingFloat);
  legRow("max landing error (m)", &LegMetrics::maxLandingError, sci);
  legRow("max |dzeta|/frame in band (deg)", &LegMetrics::maxKneeStepInBandDeg, fixed);
  legRow("max |dzeta|/frame out of band (deg)", &LegMetrics::maxKneeStepOutBandDeg, fixed);
  legRow("singular-band entries per cycle", &LegMetrics::singularEntriesPerCycle, fixed);
  legRow("singular-band time per cycle (s)", &LegMetrics::singularTimePerCycle, fixed);
  printRow(out, "stances measured", std::to_string(right.stances), std::to_string(left.stances));
  printRow(out, "landings measured", std::to_string(right.landings), std::to_string(left.landings));

  out << "\n";
  if (run.stopReason)
    out << "Run: FAIL, the walk stopped early: " << *run.stopReason << "\n";
  const bool passed = !run.stopReason && metrics.meetsLimits();
  out << "Result: " << (passed ? "PASS" : "FAIL")
      << " (limits: stance slip, ground penetration and landing float each <= "
      << format("%.0e", kMaxStanceSlip) << " m; the singular band is |sin zeta| < "
      << model.singularThreshold() << ")\n";
}

Json legJson(const LegMetrics& leg) {
  Json out;
  out["max_stance_slip_m"] = leg.maxStanceSlip;
  out["max_penetration_m"] = leg.maxPenetration;
  out["max_landing_float_m"] = leg.maxLandingFloat;
  out["max_landing_error_m"] = leg.maxLandingError;
  out["max_dzeta_per_frame_in_band_deg"] = leg.maxKneeStepInBandDeg;
  out["max_dzeta_per_frame_out_of_band_deg"] = leg.maxKneeStepOutBandDeg;
  out["singular_entries_per_cycle"] = leg.singularEntriesPerCycle;
  out["singular_time_per_cycle_s"] = leg.singularTimePerCycle;
  out["stances"] = leg.stances;
  out["landings"] = leg.landings;
  return out;
}

Json metricsJson(const GaitModel& model, const GaitMetrics& metrics, const CheckedRun& run) {
  Json out;
  out["passed"] = !run.stopReason && metrics.meetsLimits();
  out["completed"] = !run.stopReason;
  out["error"] = run.stopReason ? Json(*run.stopReason) : Json(nullptr);
  out["solver"] = toString(model.parameters().solver);
  out["direction"] = toString(model.parameters().direction);
  out["frames"] = metrics.frames;
  out["cycles"] = metrics.cycles;
  out["cycle_duration_s"] = metrics.cycleDuration;
  out["stride_length_m"] = metrics.strideLength;
  out["cadence_steps_per_min"] = metrics.cadence;
  out["speed_m_per_s"] = metrics.speed;
  out["max_ik_residual_m"] = metrics.maxIkResidual;
  out["singular_threshold"] = model.singularThreshold();
  out["limits"] = {{"max_stance_slip_m", kMaxStanceSlip},
                   {"max_penetration_m", kMaxGroundPenetration},
                   {"max_landing_float_m", kMaxLandingFloat}};
  out["legs"] = {{"right", legJson(metrics.legs[static_cast<int>(Side::Right)])},
                 {"left", legJson(metrics.legs[static_cast<int>(Side::Left)])}};
  return out;
}

} // namespace

void registerCheckCommand(CLI::App& app) {
  struct Options {
    ConfigOptions config;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  auto* command = app.add_subcommand(
      "check", "Validate the configuration, run the walk and print its metrics against the "
               "limits (exit 0 when met, 1 when not)");
  addConfigOptions(*command, options->config);
  command->add_flag("--json", options->json, "Print the metrics as one JSON object");
  command->callback([options] {
    const GaitModel model = loadModel(options->config);
    const CheckedRun run = runWalk(model);
    const GaitMetrics metrics = computeMetrics(model, run.frames);
    if (options->json)
      std::cout << metricsJson(model, metrics, run).dump(2) << "\n";
    else
      printTable(std::cout, model, metrics, run);
    std::cout.flush();
    if (run.stopReason || !metrics.meetsLimits())
      throw CheckFailed{};
  });
}

} // namespace gaitscope::app
