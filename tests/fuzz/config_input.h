#pragma once
// One fuzz_config input, run through the app's configuration reading (gaitscope_config) and,
// for a feasible walk, its first frames. Header-only and shared by the fuzz target
// (fuzz_config.cpp) and the regression tests of its findings (tests/cli/), so a finding is
// reproduced exactly as the fuzzer ran it.
//
// Input framing (README.md): the leading lines that start with "--set " are the overrides,
// one per line, in order (the text after "--set ", up to the newline); the rest of the
// input, from the first other line on, is the configuration file's content. When nothing
// follows the --set lines there is no configuration file (the built-in defaults).
//
// A finding is anything the command line would not turn into a clean message: a crash, a
// sanitizer report, an exception other than UsageError (exit 2) or ReachLostError (exit 3)
// (both are left to propagate), an empty message or nlohmann's own text in one, and for a
// walk that validation accepted a frame with a NaN or an infinite position or angle.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gaitscope/analysis/metrics.h"
#include "gaitscope/io/config.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/solver/walk.h"

namespace gaitscope::fuzz {

/// Frames simulated per feasible input (the walk itself may be millions of frames long):
/// the default walk and its turn, so that one input takes a millisecond or so.
inline constexpr int kMaxFrames = 400;

/// The name messages give the configuration document.
inline constexpr const char* kDocumentName = "fuzz.json";

/// An input split into its parts.
struct ConfigInput {
  std::vector<std::string> sets;            ///< the --set overrides, without "--set "
  std::optional<std::string_view> document; ///< the configuration file's text, if any
};

inline ConfigInput splitConfigInput(std::string_view text) {
  constexpr std::string_view kSetPrefix = "--set ";
  ConfigInput input;
  while (text.substr(0, kSetPrefix.size()) == kSetPrefix) {
    const std::size_t end = text.find('\n');
    input.sets.emplace_back(text.substr(kSetPrefix.size(), end - std::min(end, kSetPrefix.size())));
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  if (!text.empty())
    input.document = text;
  return input;
}

/// What became of an input.
struct ConfigOutcome {
  enum class Kind { Walked, UsageError, ReachLost };
  Kind kind = Kind::Walked;
  std::string message; ///< the error's message (UsageError, ReachLost)
  int frames = 0;      ///< frames simulated after frame 0 (Walked)
  std::string finding; ///< what is wrong, empty when nothing is
};

namespace detail {

inline std::string checkMessage(const std::string& message, std::string_view input) {
  if (message.empty())
    return "an error without a message";
  // nlohmann's exception texts ("[json.exception.parse_error.101] …") must never reach
  // users; the input itself, quoted in a message, may of course contain the words.
  constexpr std::string_view kLibraryText = "[json.exception.";
  if (message.find(kLibraryText) != std::string::npos &&
      input.find(kLibraryText) == std::string_view::npos)
    return "nlohmann's text in a message: " + message;
  return {};
}

inline bool finiteFrame(const solver::FrameData& frame) {
  bool finite = std::isfinite(frame.time) && std::isfinite(frame.cyclePercent) &&
                std::isfinite(frame.heading);
  for (const solver::LegFrame& leg : frame.legs)
    finite = finite && std::isfinite(leg.hipAngle) && std::isfinite(leg.kneeFlexion) &&
             std::isfinite(leg.detJ) && std::isfinite(leg.absSinKnee) &&
             !std::isnan(leg.conditionNumber) /* ∞ when the knee is straight */ &&
             std::isfinite(leg.ikResidual);
  for (const auto& joint : frame.joints)
    finite = finite && std::isfinite(joint.x) && std::isfinite(joint.y) && std::isfinite(joint.z);
  return finite;
}

/// The first frames as `simulate` and `check` would use them (CSV rows, metrics).
inline void walkFirstFrames(const solver::GaitModel& model, ConfigOutcome& outcome) {
  solver::WalkSimulator walk(model);
  analysis::MetricsAccumulator metrics(model);
  const auto use = [&](const solver::FrameData& frame) {
    if (outcome.finding.empty() && !finiteFrame(frame))
      outcome.finding = "frame " + std::to_string(frame.frame) +
                        " of an accepted walk is not finite: " + io::csvRow(frame);
    metrics.add(frame);
    (void)io::csvRow(frame);
  };
  use(walk.current());
  while (outcome.frames < kMaxFrames && !walk.finished()) {
    use(walk.advance());
    ++outcome.frames;
  }
  (void)metrics.result();
}

} // namespace detail

/// Runs one input. Exceptions other than UsageError and ReachLostError propagate.
inline ConfigOutcome runConfigInput(std::string_view text) {
  const ConfigInput input = splitConfigInput(text);
  ConfigOutcome outcome;
  try {
    const solver::GaitModel model =
        io::loadModelFromText(input.document, kDocumentName, input.sets, "--set");
    detail::walkFirstFrames(model, outcome);
  } catch (const io::UsageError& error) {
    outcome.kind = ConfigOutcome::Kind::UsageError;
    outcome.message = error.what();
  } catch (const solver::ReachLostError& error) {
    outcome.kind = ConfigOutcome::Kind::ReachLost;
    outcome.message = error.what();
  }
  if (outcome.kind != ConfigOutcome::Kind::Walked)
    outcome.finding = detail::checkMessage(outcome.message, text);
  return outcome;
}

} // namespace gaitscope::fuzz
