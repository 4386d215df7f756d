// The per-frame column table (frame_columns.h). The CSV's order is a stable interface:
// later additions go at the end (sigma_* came after the joints); the frame files' own
// columns sit between the CSV's, where the frame files have always had them.
#include "gaitscope/solver/frame_columns.h"

#include <algorithm>
#include <vector>

namespace gaitscope::solver {
namespace {

using Reader = ColumnValue (*)(const FrameData&, int);

constexpr int kRight = static_cast<int>(Side::Right), kLeft = static_cast<int>(Side::Left);

const LegFrame& legOf(const FrameData& frame, int side) {
  return frame.legs[static_cast<std::size_t>(side)];
}

// Readers of one leg's member; the column's argument is the side.
template <double LegFrame::*Member> ColumnValue legNumber(const FrameData& frame, int side) {
  return legOf(frame, side).*Member;
}
template <bool LegFrame::*Member> ColumnValue legFlag(const FrameData& frame, int side) {
  return legOf(frame, side).*Member ? 1 : 0;
}
ColumnValue legBranch(const FrameData& frame, int side) {
  return std::string_view(toString(legOf(frame, side).branch));
}
// A joint coordinate; the argument is 3·joint + axis.
ColumnValue jointCoordinate(const FrameData& frame, int coordinate) {
  return frame.joints[static_cast<std::size_t>(coordinate / 3)][coordinate % 3];
}

/// Where a column goes.
enum class Goes { Both, CsvOnly, FieldsOnly, FieldsHereCsvLast };

class TableBuilder {
public:
  void add(std::string name, std::string unit, std::string meaning, ColumnKind kind, Goes goes,
           Reader read, int argument = 0) {
    const bool angle = unit == "degrees"; // the reader gives radians
    FrameColumn column{std::move(name),          std::move(unit),      std::move(meaning), kind,
                       goes != Goes::FieldsOnly, goes != Goes::CsvOnly};
    column.csvLast = goes == Goes::FieldsHereCsvLast;
    column.read = read;
    column.argument = argument;
    column.angle = angle;
    columns.push_back(std::move(column));
  }
  /// `<stem>_r<suffix>` and `<stem>_l<suffix>`, right leg first.
  void addLegs(const std::string& stem, const std::string& suffix, const std::string& unit,
               const std::string& meaning, ColumnKind kind, Goes goes, Reader read) {
    addLeg(stem, suffix, kRight, unit, meaning, kind, goes, read);
    addLeg(stem, suffix, kLeft, unit, meaning, kind, goes, read);
  }
  void addLeg(const std::string& stem, const std::string& suffix, int side, const std::string& unit,
              const std::string& meaning, ColumnKind kind, Goes goes, Reader read) {
    add(stem + (side == kRight ? "_r" : "_l") + suffix, unit,
        (side == kRight ? "right leg: " : "left leg: ") + meaning, kind, goes, read, side);
  }

  std::vector<FrameColumn> columns;
};

std::vector<FrameColumn> buildTable() {
  using K = ColumnKind;
  TableBuilder t;
  t.add("frame", "", "frame number, from 0", K::Integer, Goes::Both,
        [](const FrameData& f, int) -> ColumnValue { return f.frame; });
  // The frame files carry the time as their first field array, TimeValue (ParaView's name).
  t.add("time", "seconds", "time since the start", K::Real, Goes::CsvOnly,
        [](const FrameData& f, int) -> ColumnValue { return f.time; });
  t.add("state", "", "the model's state: 0 rest or turn, 1–6 as in the paper", K::Integer,
        Goes::Both, [](const FrameData& f, int) -> ColumnValue { return f.state; });
  t.add("cycle", "", "walking cycle: 0 before the first step, then 1, 2, … over the whole run",
        K::Integer, Goes::FieldsOnly,
        [](const FrameData& f, int) -> ColumnValue { return f.cycle; });
  t.add("cycle_percent", "%", "progress through the current cycle's States 1–6, 0–100", K::Real,
        Goes::Both, [](const FrameData& f, int) -> ColumnValue { return f.cyclePercent; });
  t.add("direction", "", "+1 walking toward +x, −1 toward −x", K::Integer, Goes::Both,
        [](const FrameData& f, int) -> ColumnValue { return f.direction; });
  t.add("heading_deg", "degrees", "yaw about +y: 0 faces +x, 180 faces −x", K::Real,
        Goes::FieldsOnly, [](const FrameData& f, int) -> ColumnValue { return f.heading; });
  const std::string theta = "θ, thigh angle from the downward vertical (+ when the knee is in "
                            "front of the hip)";
  const std::string zeta = "ζ ≥ 0, knee flexion (angle between thigh and shank)";
  for (const int side : {kRight, kLeft}) { // theta_r, zeta_r, theta_l, zeta_l
    t.addLeg("theta", "_deg", side, "degrees", theta, K::Real, Goes::Both,
             legNumber<&LegFrame::hipAngle>);
    t.addLeg("zeta", "_deg", side, "degrees", zeta, K::Real, Goes::Both,
             legNumber<&LegFrame::kneeFlexion>);
  }
  t.addLegs("detj", "", "square metres", "det J = u·L·sin ζ of the leg's Jacobian", K::Real,
            Goes::Both, legNumber<&LegFrame::detJ>);
  t.addLegs("abs_sin_zeta", "", "", "|sin ζ|", K::Real, Goes::FieldsOnly,
            legNumber<&LegFrame::absSinKnee>);
  t.addLegs("singular", "", "", "1 when |sin ζ| is below singular_threshold, else 0", K::Integer,
            Goes::Both, legFlag<&LegFrame::singular>);
  // stance_r/stance_l joined the CSV late: at its end there, in their old place here.
  t.addLegs("stance", "", "", "1 when the foot carries the body (planted), else 0", K::Integer,
            Goes::FieldsHereCsvLast, legFlag<&LegFrame::stance>);
  t.addLegs("branch", "", "",
            "the inverse-Jacobian formula the solver used this frame: regular or singular", K::Text,
            Goes::CsvOnly, legBranch);
  for (std::size_t joint = 0; joint < kJointCount; ++joint) {
    const std::string name(kJointNames[joint]);
    for (int axis = 0; axis < 3; ++axis) {
      const char letter = "xyz"[axis];
      t.add(name + "_" + letter, "metres",
            std::string("world ") + letter + " of the " + name + " joint", K::Real, Goes::CsvOnly,
            jointCoordinate, static_cast<int>(3 * joint) + axis);
    }
  }
  for (const int side : {kRight, kLeft}) { // sigma_min_r, sigma_max_r, sigma_min_l, …
    t.addLeg("sigma_min", "", side, "metres per radian",
             "smaller singular value of the foot Jacobian (→ 0 as the knee straightens)", K::Real,
             Goes::Both, legNumber<&LegFrame::sigmaMin>);
    t.addLeg("sigma_max", "", side, "metres per radian",
             "larger singular value of the foot Jacobian", K::Real, Goes::Both,
             legNumber<&LegFrame::sigmaMax>);
  }
  return std::move(t.columns);
}

} // namespace

std::string_view columnKindName(ColumnKind kind) {
  switch (kind) {
  case ColumnKind::Integer:
    return "integer";
  case ColumnKind::Text:
    return "text";
  case ColumnKind::Real:
    break;
  }
  return "real";
}

std::span<const FrameColumn> frameColumns() {
  static const std::vector<FrameColumn> table = buildTable();
  return table;
}

std::span<const FrameColumn* const> csvColumns() {
  static const std::vector<const FrameColumn*> columns = [] {
    std::vector<const FrameColumn*> chosen;
    for (const bool last : {false, true})
      for (const FrameColumn& column : frameColumns())
        if (column.csv && column.csvLast == last)
          chosen.push_back(&column);
    return chosen;
  }();
  return columns;
}

const FrameColumn* findFrameColumn(std::string_view name) {
  const auto columns = frameColumns();
  const auto found = std::find_if(columns.begin(), columns.end(),
                                  [&](const FrameColumn& column) { return column.name == name; });
  return found == columns.end() ? nullptr : &*found;
}

} // namespace gaitscope::solver
