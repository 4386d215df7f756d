// angles.csv and gait.mot of an export agree with the .vtp field data frame by frame (both
// read the frame-column table), and
// the .mot follows OpenSim's format and the sign conventions of its gait models.
#include <cmath>
#include <cstdio>
#include <string>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPolyData.h>

#include <glm/geometric.hpp>

#include "export_test_support.h"
#include "gaitscope/io/csv.h"
#include "gaitscope/solver/frame_columns.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::io;

using namespace gaitscope;
using namespace gaitscope::exporttest;

namespace {

std::string skeletonFile(int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "frames/frame_%06d.vtp", frame);
  return name;
}

/// gait.mot split into its header lines, column labels and numeric rows.
struct MotFile {
  std::vector<std::string> header;
  Table table;
};

MotFile parseMot(const std::string& text) {
  MotFile mot;
  const std::vector<std::string> lines = splitLines(text);
  std::size_t line = 0;
  for (; line < lines.size() && lines[line] != "endheader"; ++line) {
    mot.header.push_back(lines[line]);
  }
  EXPECT_LT(line, lines.size()) << "no endheader line";
  if (line + 1 >= lines.size()) {
    return mot;
  }
  mot.table.columns = split(lines[line + 1], '\t');
  for (std::size_t i = line + 2; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const std::string& cell : split(lines[i], '\t')) {
      row.push_back(parseNumber(cell));
    }
    EXPECT_EQ(row.size(), mot.table.columns.size()) << "line " << i + 1;
    mot.table.rows.push_back(std::move(row));
  }
  return mot;
}

bool hasHeaderLine(const MotFile& mot, const std::string& line) {
  return std::find(mot.header.begin(), mot.header.end(), line) != mot.header.end();
}

/// Signed angle from `from` to `to` about `axis` (right-handed), radians.
double signedAngle(glm::dvec3 from, glm::dvec3 to, glm::dvec3 axis) {
  return std::atan2(glm::dot(glm::cross(from, to), axis), glm::dot(from, to));
}

} // namespace

// Both read the frame-column table: the CSV its `csv` columns, each frame file its
// `fieldData` columns as field arrays after TimeValue, in table order, as int or double
// arrays by kind; a column both carry has the same value in both, exactly (angles to the
// last bit: the frame files scale by 180/π, see FrameColumn::fieldValue).
TEST(ExportTables, CsvAndFrameFieldDataAreTheColumnTablesAndAgreeExactly) {
  const ExportedWalk& walk = exportedWalk();
  const std::string text = readText(walk.folder / "angles.csv");
  EXPECT_EQ(splitLines(text).at(0), csvHeader());
  const Table csv = parseCsv(text);
  ASSERT_EQ(csv.rows.size(), walk.frames.size());
  std::vector<std::string> expectedArrays = {"TimeValue"};
  for (const FrameColumn& column : frameColumns())
    if (column.fieldData)
      expectedArrays.push_back(column.name);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    auto frame = readPolyData(walk.folder / skeletonFile(static_cast<int>(i)));
    vtkFieldData* fields = frame->GetFieldData();
    std::vector<std::string> arrays;
    for (int a = 0; a < fields->GetNumberOfArrays(); ++a) {
      const std::string name = fields->GetAbstractArray(a)->GetName();
      if (name != "joint_names" && name != "bone_names")
        arrays.push_back(name);
    }
    ASSERT_EQ(arrays, expectedArrays);
    const std::vector<double>& row = csv.rows[i];
    EXPECT_EQ(row[csv.column("time")], fieldValue(frame, "TimeValue"));
    EXPECT_EQ(fieldValue(frame, "TimeValue"), walk.frames[i].time);
    for (const FrameColumn& column : frameColumns()) {
      if (!column.fieldData)
        continue;
      vtkAbstractArray* array = fields->GetAbstractArray(column.name.c_str());
      const ColumnValue value = column.fieldValue(walk.frames[i]);
      if (column.kind == ColumnKind::Integer) {
        ASSERT_NE(vtkIntArray::SafeDownCast(array), nullptr) << column.name;
        EXPECT_EQ(fieldValue(frame, column.name.c_str()), std::get<int>(value)) << column.name;
      } else {
        ASSERT_NE(vtkDoubleArray::SafeDownCast(array), nullptr) << column.name;
        EXPECT_EQ(fieldValue(frame, column.name.c_str()), std::get<double>(value)) << column.name;
      }
      if (!column.csv)
        continue;
      const double csvValue = row[csv.column(column.name)];
      const double field = fieldValue(frame, column.name.c_str());
      if (!column.angle) { // shortest round-trip text against the binary double: exact
        EXPECT_EQ(csvValue, field) << column.name;
      } else { // the frame files' own degree conversion: the same to the last bit
        EXPECT_LE(std::abs(csvValue - field),
                  std::abs(std::nextafter(csvValue, HUGE_VAL) - csvValue))
            << column.name;
      }
    }
    double pelvis[3];
    frame->GetPoint(0, pelvis);
    EXPECT_EQ(row[csv.column("pelvis_x")], pelvis[0]);
    EXPECT_EQ(row[csv.column("pelvis_y")], pelvis[1]);
  }
}

// README.txt describes the frame files' field data in words: it names every field column
// (a leg pair may be written stem_r/l).
TEST(ExportTables, TheReadmeNamesEveryFieldColumn) {
  const std::string readme = readText(exportedWalk().folder / "README.txt");
  for (const FrameColumn& column : frameColumns()) {
    if (!column.fieldData)
      continue;
    const std::string& name = column.name;
    const bool pair = name.ends_with("_r") || name.ends_with("_l");
    const bool named =
        readme.find(name) != std::string::npos ||
        (pair && readme.find(name.substr(0, name.size() - 2) + "_r/l") != std::string::npos);
    EXPECT_TRUE(named) << "README.txt does not mention " << name;
  }
}

TEST(ExportTables, MotHeaderAndLayoutFollowOpenSim) {
  const ExportedWalk& walk = exportedWalk();
  const std::string text = readText(walk.folder / "gait.mot");
  const MotFile mot = parseMot(text);
  EXPECT_TRUE(hasHeaderLine(mot, "version=1"));
  EXPECT_TRUE(hasHeaderLine(mot, "inDegrees=yes"));
  EXPECT_TRUE(hasHeaderLine(mot, "nRows=" + std::to_string(walk.frames.size())));
  EXPECT_TRUE(hasHeaderLine(mot, "nColumns=" + std::to_string(mot.table.columns.size())));
  ASSERT_FALSE(mot.table.columns.empty());
  EXPECT_EQ(mot.table.columns[0], "time");
  for (const char* name : {"pelvis_tx", "pelvis_ty", "pelvis_tz", "pelvis_rotation",
                           "hip_flexion_r", "knee_angle_r", "hip_flexion_l", "knee_angle_l"}) {
    mot.table.column(name); // fails when missing
  }
  EXPECT_EQ(mot.table.rows.size(), walk.frames.size());
  bool inTable = false;
  for (const std::string& line : splitLines(text)) {
    EXPECT_TRUE(line.empty() || (line.back() != ' ' && line.back() != '\t'))
        << "trailing whitespace: '" << line << "'";
    if (inTable) { // '.' decimal point, tab-separated: no ',' and no blanks in the table
      EXPECT_EQ(line.find_first_of(", "), std::string::npos) << "in: " << line;
    }
    inTable = inTable || line == "endheader";
  }
  // Time strictly increasing with the configured uniform step.
  for (std::size_t i = 1; i < mot.table.rows.size(); ++i) {
    const double step = mot.table.rows[i][0] - mot.table.rows[i - 1][0];
    EXPECT_GT(step, 0.0);
    EXPECT_NEAR(step, walk.parameters.timeStep, 1e-9) << "row " << i;
  }
}

TEST(ExportTables, MotAgreesWithTheFrameFieldDataAndPelvisJoint) {
  const ExportedWalk& walk = exportedWalk(/*withTurn=*/true);
  const MotFile mot = parseMot(readText(walk.folder / "gait.mot"));
  const Table& table = mot.table;
  ASSERT_EQ(table.rows.size(), walk.frames.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    auto frame = readPolyData(walk.folder / skeletonFile(static_cast<int>(i)));
    const std::vector<double>& row = table.rows[i];
    EXPECT_EQ(row[table.column("time")], fieldValue(frame, "TimeValue"));
    EXPECT_NEAR(row[table.column("hip_flexion_r")], fieldValue(frame, "theta_r_deg"), 1e-12);
    EXPECT_NEAR(row[table.column("hip_flexion_l")], fieldValue(frame, "theta_l_deg"), 1e-12);
    EXPECT_NEAR(row[table.column("knee_angle_r")], -fieldValue(frame, "zeta_r_deg"), 1e-12);
    EXPECT_NEAR(row[table.column("knee_angle_l")], -fieldValue(frame, "zeta_l_deg"), 1e-12);
    EXPECT_NEAR(row[table.column("pelvis_rotation")], fieldValue(frame, "heading_deg"), 1e-12);
    double pelvis[3];
    frame->GetPoint(0, pelvis);
    EXPECT_NEAR(row[table.column("pelvis_tx")], pelvis[0], 1e-12);
    EXPECT_NEAR(row[table.column("pelvis_ty")], pelvis[1], 1e-12);
    EXPECT_NEAR(row[table.column("pelvis_tz")], pelvis[2], 1e-12);
  }
}

// The .mot's angles, derived independently from the exported joint positions with OpenSim's
// conventions (ground: x forward, y up, z right; hip and knee rotate about the body's +z;
// pelvis_rotation about +y), over a walk that turns around.
TEST(ExportTables, MotAnglesMatchOpenSimConventionsOnTheJointPositions) {
  const ExportedWalk& walk = exportedWalk(/*withTurn=*/true);
  const MotFile mot = parseMot(readText(walk.folder / "gait.mot"));
  const Table& table = mot.table;
  ASSERT_EQ(table.rows.size(), walk.frames.size());
  bool facedBackward = false;
  bool kneeFlexed = false;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const std::vector<double>& row = table.rows[i];
    const FrameData& frame = walk.frames[i];
    const double rotation = row[table.column("pelvis_rotation")] / kDegreesPerRadian;
    // R_y(ψ) maps the pelvis's right axis +z to (sin ψ, 0, cos ψ): the hips must lie on it.
    const glm::dvec3 right(std::sin(rotation), 0.0, std::cos(rotation));
    const glm::dvec3 hipAxis = frame.joint(Joint::HipR) - frame.joint(Joint::HipL);
    EXPECT_NEAR(glm::dot(glm::normalize(hipAxis), right), 1.0, 1e-9);
    facedBackward = facedBackward || std::cos(rotation) < -0.99;
    const glm::dvec3 down(0.0, -1.0, 0.0);
    for (Side side : {Side::Right, Side::Left}) {
      const bool r = side == Side::Right;
      const glm::dvec3 hip = frame.joint(r ? Joint::HipR : Joint::HipL);
      const glm::dvec3 knee = frame.joint(r ? Joint::KneeR : Joint::KneeL);
      const glm::dvec3 foot = frame.joint(r ? Joint::FootR : Joint::FootL);
      const double hipFlexion = signedAngle(down, knee - hip, right) * kDegreesPerRadian;
      const double kneeAngle = signedAngle(knee - hip, foot - knee, right) * kDegreesPerRadian;
      EXPECT_NEAR(row[table.column(r ? "hip_flexion_r" : "hip_flexion_l")], hipFlexion, 1e-6);
      EXPECT_NEAR(row[table.column(r ? "knee_angle_r" : "knee_angle_l")], kneeAngle, 1e-6);
      // gait2392's knee_angle range is −120°…+10°: flexion is negative.
      EXPECT_LE(row[table.column(r ? "knee_angle_r" : "knee_angle_l")], 1e-9);
      kneeFlexed = kneeFlexed || kneeAngle < -10.0;
    }
  }
  EXPECT_TRUE(facedBackward) << "the walk was meant to turn around";
  EXPECT_TRUE(kneeFlexed);
}
