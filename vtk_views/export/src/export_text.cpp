#include "export_text.h"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "gaitscope_export/export.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

namespace gaitscope::views::exporting {

namespace {
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
} // namespace

std::string formatNumber(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

CheckedFile::CheckedFile(std::filesystem::path path) : path_(std::move(path)) {
  out_.imbue(std::locale::classic());
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    fail("cannot create");
  }
}

CheckedFile::~CheckedFile() = default; // an unfinished file is removed with its folder

void CheckedFile::write(std::string_view text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (!out_) {
    fail("cannot write");
  }
}

void CheckedFile::close() {
  out_.flush();
  if (!out_) {
    fail("cannot write");
  }
  out_.close();
  if (out_.fail()) {
    fail("cannot close");
  }
}

void CheckedFile::fail(const char* what) const {
  const int error = errno;
  throw ExportWriteError(std::string(what) + " " + path_.string() +
                         (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}

PvdWriter::PvdWriter(std::filesystem::path path) : file_(std::move(path)) {
  file_.write("<?xml version=\"1.0\"?>\n"
              "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
              "  <Collection>\n");
}

void PvdWriter::addDataSet(double timestep, int part, std::string_view name,
                           std::string_view file) {
  std::string line = "    <DataSet timestep=\"";
  line += formatNumber(timestep);
  line += "\" group=\"\" part=\"";
  line += std::to_string(part);
  line += "\" name=\"";
  line += name;
  line += "\" file=\"";
  line += file;
  line += "\"/>\n";
  file_.write(line);
}

void PvdWriter::finish() {
  file_.write("  </Collection>\n</VTKFile>\n");
  file_.close();
}

const std::vector<std::string>& MotWriter::columnLabels() {
  static const std::vector<std::string> labels = {
      "time",          "pelvis_rotation", "pelvis_tx",     "pelvis_ty",   "pelvis_tz",
      "hip_flexion_r", "knee_angle_r",    "hip_flexion_l", "knee_angle_l"};
  return labels;
}

MotWriter::MotWriter(std::filesystem::path path, int rows)
    : file_(std::move(path)), expectedRows_(rows) {
  std::string header = "gaitscope\nversion=1\nnRows=" + std::to_string(rows) +
                       "\nnColumns=" + std::to_string(columnLabels().size()) +
                       "\ninDegrees=yes\n\n"
                       "Units are S.I. units (second, meters, Newtons, ...)\n"
                       "Angles are in degrees.\n\n"
                       "endheader\n";
  for (std::size_t i = 0; i < columnLabels().size(); ++i) {
    header += (i == 0 ? "" : "\t");
    header += columnLabels()[i];
  }
  header += '\n';
  file_.write(header);
}

void MotWriter::addFrame(const FrameData& frame) {
  if (rows_ > 0 && !(frame.time > lastTime_)) {
    throw ExportWriteError("gait.mot: time must strictly increase, but frame " +
                           std::to_string(frame.frame) + " has time " + formatNumber(frame.time) +
                           " s after " + formatNumber(lastTime_) + " s");
  }
  if (rows_ == expectedRows_) {
    throw ExportWriteError("gait.mot: more frames than the " + std::to_string(expectedRows_) +
                           " announced in its header");
  }
  const glm::dvec3& pelvis = frame.joint(Joint::Pelvis);
  const LegFrame& right = frame.leg(Side::Right);
  const LegFrame& left = frame.leg(Side::Left);
  // OpenSim's ground frame is ours (x forward, y up, z right); hip flexion is θ and the
  // knee angle is negative in flexion (range −120°…+10° in gait2392), hence −ζ.
  const std::array<double, 9> values = {frame.time,
                                        frame.heading * kDegreesPerRadian,
                                        pelvis.x,
                                        pelvis.y,
                                        pelvis.z,
                                        right.hipAngle * kDegreesPerRadian,
                                        -right.kneeFlexion * kDegreesPerRadian,
                                        left.hipAngle * kDegreesPerRadian,
                                        -left.kneeFlexion * kDegreesPerRadian};
  std::string row;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) {
      row += '\t';
    }
    // −0 reads as 0 but looks odd in a table.
    row += formatNumber(values[i] == 0.0 ? 0.0 : values[i]);
  }
  row += '\n';
  file_.write(row);
  lastTime_ = frame.time;
  ++rows_;
}

void MotWriter::finish() {
  if (rows_ != expectedRows_) {
    throw ExportWriteError("gait.mot: " + std::to_string(rows_) + " rows written but " +
                           std::to_string(expectedRows_) + " announced in its header");
  }
  file_.close();
}

} // namespace gaitscope::views::exporting
