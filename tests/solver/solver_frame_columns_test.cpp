// The per-frame column table: every column reads what its name says from a FrameData (read
// here from the struct's own members), names are unique, kinds match the values, and the
// CSV's stable column order is kept; the row writer copies each column from where it lives.
#include <algorithm>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "gaitscope/solver/frame_columns.h"
#include "gaitscope/solver/frame_row_writer.h"
#include "gaitscope/solver/gait_model.h"
#include "gaitscope/solver/walk.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace {

/// A walk with a turn, so direction, heading and both branches vary.
const std::vector<FrameData>& walkFrames() {
  static const std::vector<FrameData> frames = [] {
    GaitParameters parameters;
    parameters.cycles = 3;
    parameters.reverseAtCycle = 1;
    return simulateWalk(GaitModel(parameters));
  }();
  return frames;
}

const FrameColumn& column(std::string_view name) {
  const FrameColumn* found = findFrameColumn(name);
  if (!found)
    throw std::runtime_error("no column " + std::string(name));
  return *found;
}

double real(std::string_view name, const FrameData& frame) {
  return std::get<double>(column(name).value(frame));
}
int integer(std::string_view name, const FrameData& frame) {
  return std::get<int>(column(name).value(frame));
}

double toDegrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

TEST(FrameColumns, NamesAreUniqueAndEveryColumnSaysWhatItIsAndWhereItGoes) {
  std::set<std::string> names;
  for (const FrameColumn& c : frameColumns()) {
    EXPECT_TRUE(names.insert(c.name).second) << "twice: " << c.name;
    EXPECT_FALSE(c.meaning.empty()) << c.name;
    EXPECT_TRUE(c.csv || c.fieldData) << c.name << " goes nowhere";
    EXPECT_NE(c.read, nullptr) << c.name;
    EXPECT_EQ(findFrameColumn(c.name), &c);
    // Frame files hold numbers only: the export writes double and int arrays.
    EXPECT_FALSE(c.fieldData && c.kind == ColumnKind::Text) << c.name;
    // Degrees at the user's edge, said in the name.
    EXPECT_EQ(c.unit == "degrees", c.name.ends_with("_deg")) << c.name;
  }
  EXPECT_EQ(findFrameColumn("no_such_column"), nullptr);
}

TEST(FrameColumns, EveryValueHasItsKindsType) {
  for (const FrameData& frame : walkFrames())
    for (const FrameColumn& c : frameColumns()) {
      const ColumnValue value = c.value(frame);
      switch (c.kind) {
      case ColumnKind::Real:
        EXPECT_TRUE(std::holds_alternative<double>(value)) << c.name;
        break;
      case ColumnKind::Integer:
        EXPECT_TRUE(std::holds_alternative<int>(value)) << c.name;
        break;
      case ColumnKind::Text:
        EXPECT_TRUE(std::holds_alternative<std::string_view>(value)) << c.name;
        break;
      }
    }
}

TEST(FrameColumns, ColumnsReadTheFramesOwnMembers) {
  bool sawBothDirections[2] = {false, false};
  for (const FrameData& f : walkFrames()) {
    EXPECT_EQ(integer("frame", f), f.frame);
    EXPECT_EQ(real("time", f), f.time);
    EXPECT_EQ(integer("state", f), f.state);
    EXPECT_EQ(integer("cycle", f), f.cycle);
    EXPECT_EQ(real("cycle_percent", f), f.cyclePercent);
    EXPECT_EQ(integer("direction", f), f.direction);
    sawBothDirections[f.direction > 0] = true;
    EXPECT_EQ(real("heading_deg", f), toDegrees(f.heading));
    for (const auto& [side, s] : {std::pair{Side::Right, "r"}, std::pair{Side::Left, "l"}}) {
      const LegFrame& leg = f.leg(side);
      const std::string suffix = std::string("_") + s;
      EXPECT_EQ(real("theta" + suffix + "_deg", f), toDegrees(leg.hipAngle));
      EXPECT_EQ(real("zeta" + suffix + "_deg", f), toDegrees(leg.kneeFlexion));
      EXPECT_EQ(real("detj" + suffix, f), leg.detJ);
      EXPECT_EQ(real("abs_sin_zeta" + suffix, f), leg.absSinKnee);
      EXPECT_EQ(integer("singular" + suffix, f), leg.singular ? 1 : 0);
      EXPECT_EQ(integer("stance" + suffix, f), leg.stance ? 1 : 0);
      EXPECT_EQ(std::get<std::string_view>(column("branch" + suffix).value(f)),
                leg.branch == IkBranch::Singular ? "singular" : "regular");
      EXPECT_EQ(real("sigma_min" + suffix, f), leg.sigmaMin);
      EXPECT_EQ(real("sigma_max" + suffix, f), leg.sigmaMax);
    }
    for (std::size_t j = 0; j < kJointCount; ++j) {
      const std::string joint(kJointNames[j]);
      EXPECT_EQ(real(joint + "_x", f), f.joints[j].x) << joint;
      EXPECT_EQ(real(joint + "_y", f), f.joints[j].y) << joint;
      EXPECT_EQ(real(joint + "_z", f), f.joints[j].z) << joint;
    }
  }
  EXPECT_TRUE(sawBothDirections[0] && sawBothDirections[1]) << "the walk should turn";
}

// Angle columns: the CSV's degrees (params::degrees) and the frame files' (× 180/π, as
// they have always been written) come from the same radians and agree to the last bit;
// every other column reads the same in both.
TEST(FrameColumns, FrameFilesScaleAnglesByTheirOwnConstant) {
  int angles = 0;
  for (const FrameData& f : walkFrames())
    for (const FrameColumn& c : frameColumns()) {
      const ColumnValue raw = c.read(f, c.argument);
      if (!c.angle) {
        EXPECT_EQ(c.fieldValue(f), c.value(f)) << c.name;
        continue;
      }
      ++angles;
      const double radians = std::get<double>(raw);
      const double shown = std::get<double>(c.value(f));
      const double field = std::get<double>(c.fieldValue(f));
      EXPECT_EQ(shown, toDegrees(radians)) << c.name;
      EXPECT_EQ(field, radians * (180.0 / std::numbers::pi)) << c.name;
      EXPECT_LE(std::abs(field - shown),
                2 * std::numeric_limits<double>::epsilon() * std::abs(shown))
          << c.name;
    }
  EXPECT_EQ(angles % 5, 0); // heading and the four leg angles, every frame
  EXPECT_GT(angles, 0);
}

// The CSV's order is a stable interface (README): the first columns, then the joints in
// kJointNames order, then the singular values, then the stance flags (csvColumns()).
TEST(FrameColumns, TheCsvColumnsKeepTheirDocumentedOrder) {
  std::vector<std::string> expected = {"frame",      "time",        "state",      "cycle_percent",
                                       "direction",  "theta_r_deg", "zeta_r_deg", "theta_l_deg",
                                       "zeta_l_deg", "detj_r",      "detj_l",     "singular_r",
                                       "singular_l", "branch_r",    "branch_l"};
  for (std::string_view joint : kJointNames)
    for (const char* axis : {"_x", "_y", "_z"})
      expected.push_back(std::string(joint) + axis);
  for (const char* name :
       {"sigma_min_r", "sigma_max_r", "sigma_min_l", "sigma_max_l", "stance_r", "stance_l"})
    expected.push_back(name);
  std::vector<std::string> csv;
  for (const FrameColumn* c : csvColumns())
    csv.push_back(c->name);
  EXPECT_EQ(csv, expected);
  // The frame files keep the stance flags where they always were, after singular_*.
  std::vector<std::string> fields;
  for (const FrameColumn& c : frameColumns())
    if (c.fieldData)
      fields.push_back(c.name);
  const auto singular = std::find(fields.begin(), fields.end(), "singular_l");
  ASSERT_NE(singular, fields.end());
  EXPECT_EQ(singular[1], "stance_r");
  EXPECT_EQ(singular[2], "stance_l");
}

} // namespace

namespace {

/// A column's value as a double, as FrameRowWriter writes it (a branch: 0 regular, 1 singular).
double number(const ColumnValue& value) {
  if (const auto* real = std::get_if<double>(&value))
    return *real;
  if (const auto* whole = std::get_if<int>(&value))
    return *whole;
  return std::get<std::string_view>(value) == "singular" ? 1.0 : 0.0;
}

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

TEST(FrameColumns, TheRowWriterCopiesEveryColumnFromWhereItLivesToTheBit) {
  std::vector<const FrameColumn*> all;
  for (const FrameColumn& c : frameColumns()) {
    EXPECT_NE(c.storage.type, ColumnStorage::Type::None) << c.name;
    EXPECT_LT(c.storage.offset, sizeof(FrameData)) << c.name;
    all.push_back(&c);
  }
  for (const auto values : {FrameRowWriter::Values::Csv, FrameRowWriter::Values::Field}) {
    const FrameRowWriter writer(all, values);
    ASSERT_EQ(writer.width(), all.size());
    // The joints' 39 coordinates are adjacent in FrameData and in the table: one copy.
    EXPECT_LE(writer.copies(), all.size() - (3 * kJointCount - 1));
    std::vector<double> row(all.size() + 1, -7.0); // one past the row: left alone
    for (const FrameData& frame : walkFrames()) {
      writer.write(frame, row.data());
      for (std::size_t i = 0; i < all.size(); ++i) {
        const ColumnValue value = values == FrameRowWriter::Values::Csv ? all[i]->value(frame)
                                                                        : all[i]->fieldValue(frame);
        ASSERT_TRUE(sameBits(row[i], number(value)))
            << all[i]->name << " frame " << frame.frame << ": " << row[i];
      }
      ASSERT_EQ(row.back(), -7.0);
    }
  }
  // The CSV's order (stance at the end) is no problem: each column is found where it lives.
  const FrameRowWriter csv(csvColumns(), FrameRowWriter::Values::Csv);
  EXPECT_EQ(csv.width(), csvColumns().size());
}

TEST(FrameColumns, TheRowWriterRefusesAColumnThatSaysNotWhereItLives) {
  FrameColumn computed = *findFrameColumn("theta_r_deg");
  computed.storage = {};
  const FrameColumn* columns[] = {&computed};
  EXPECT_THROW(FrameRowWriter(columns, FrameRowWriter::Values::Csv), std::invalid_argument);
}
