// normalised_cycle.csv and the README's gait events (see export_realism.h).
#include "export_realism.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "export_text.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;

namespace gaitscope::views::exporting {
namespace {

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) {
    return "n/a";
  }
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string sideName(Side side) {
  return side == Side::Right ? "right" : "left";
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + " " : text + std::string(width - text.size(), ' ');
}

} // namespace

RealismRecorder::RealismRecorder(const GaitModel& model, const NormativeReference& reference,
                                 std::string referenceClass)
    : model_(model), referenceClass_(std::move(referenceClass)), metrics_(model),
      realism_(reference) {}

void RealismRecorder::add(const FrameData& frame) {
  metrics_.add(frame);
  realism_.add(frame);
  for (const GaitEvent& event : detector_.add(frame)) {
    if (events_.size() < kMaxListed) {
      events_.push_back(event);
    }
    ++eventCount_;
  }
  for (const Stride& stride : detector_.completedStrides()) {
    if (strides_.size() < kMaxListed) {
      strides_.push_back(stride);
    }
    ++strideCount_;
  }
}

RealismReport RealismRecorder::report() const {
  return realism_.report(metrics_.result().speed, model_.legLength(), referenceClass_);
}

void RealismRecorder::writeCycle(const std::filesystem::path& path) const {
  std::ostringstream text;
  writeNormalisedCycleCsv(text, report().cycle);
  CheckedFile file(path);
  file.write(text.str());
  file.close();
}

std::string RealismRecorder::readmeSection() const {
  const RealismReport r = report();
  std::string text = "\nGait events and realism\n-----------------------\n";
  text += "From the model's own foot contact (stance_r/l): foot strike = the first planted "
          "frame after a\nswing, foot off = the last planted frame before the foot lifts. A "
          "leg's cycle (stride) runs\nfrom its foot strike to its next one, both frames "
          "included; percentages are of the stride's\nduration. Strides through a stop or "
          "the turn are not counted.\n\n";
  for (const Side side : {Side::Right, Side::Left}) {
    const auto& leg = r.events.legs[static_cast<int>(side)];
    text += padded(sideName(side) + ":", 7) + std::to_string(leg.strides) + " complete strides";
    if (leg.strides > 0) {
      text += ", foot off (= stance) " + fixed(leg.footOffPercent, 1) + " %, swing " +
              fixed(leg.swingPercent, 1) + " %, stride " + fixed(leg.durationSeconds, 3) + " s";
    }
    text += "\n";
  }
  text += "double support: " + fixed(r.doubleSupportPercent(), 1) + " % of a stride\n";
  text += "Sagittal scores (not the 9-angle GPS) against the \"" + r.referenceClass +
          "\" class of Schwartz et al. 2008,\n" +
          (r.referenceClassByName
               ? std::string("named")
               : "nearest to the dimensionless speed " + fixed(r.dimensionlessSpeed, 3)) +
          ":\n  GVS thigh " + fixed(r.scores.gvsThighDeg[0], 2) + " / " +
          fixed(r.scores.gvsThighDeg[1], 2) + " deg, GVS knee " + fixed(r.scores.gvsKneeDeg[0], 2) +
          " / " + fixed(r.scores.gvsKneeDeg[1], 2) + " deg (right / left),\n  sagittal GPS " +
          fixed(r.scores.gpsDeg, 2) + " deg; the class's foot off " +
          fixed(r.referenceFootOffPercent, 0) + " %.\n";
  text += "normalised_cycle.csv: the strides averaged at 0, 1, ..., 100 % of the cycle (an "
          "empty cell: that\nleg has no complete stride).\n";

  text += "\nEvents (" + std::to_string(eventCount_) + ")\n";
  text += "event        leg    frame  time_s\n";
  for (const GaitEvent& event : events_) {
    text += padded(toString(event.type), 13) + padded(sideName(event.side), 7) +
            padded(std::to_string(event.frame), 7) + formatNumber(event.timeSeconds) + "\n";
  }
  if (eventCount_ > events_.size()) {
    text += "... and " + std::to_string(eventCount_ - events_.size()) + " more\n";
  }
  text += "\nStrides (" + std::to_string(strideCount_) + ")\n";
  text += "leg    strike_frame  foot_off_frame  next_strike_frame  foot_off_percent  "
          "double_support_percent\n";
  for (const Stride& stride : strides_) {
    text += padded(sideName(stride.side), 7) + padded(std::to_string(stride.strikeFrame), 14) +
            padded(std::to_string(stride.footOffFrame), 16) +
            padded(std::to_string(stride.nextStrikeFrame), 19) +
            padded(fixed(stride.footOffPercent, 2), 18) + fixed(stride.doubleSupportPercent, 2) +
            "\n";
  }
  if (strideCount_ > strides_.size()) {
    text += "... and " + std::to_string(strideCount_ - strides_.size()) + " more\n";
  }
  return text;
}

} // namespace gaitscope::views::exporting
