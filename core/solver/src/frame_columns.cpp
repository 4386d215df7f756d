// The per-frame column table (frame_columns.h). The CSV's order is a stable interface:
// later additions go at the end (sigma_* came after the joints); the frame files' own
// columns sit between the CSV's, where the frame files have always had them.
#include "gaitscope/solver/frame_columns.h"

#include <algorithm>
#include <type_traits>
#include <vector>

namespace gaitscope::solver {
namespace {

using Reader = ColumnValue (*)(const FrameData&, int);
using Storage = ColumnStorage::Type;

constexpr int kRight = static_cast<int>(Side::Right), kLeft = static_cast<int>(Side::Left);

const LegFrame& legOf(const FrameData& frame, int side) {
  return frame.legs[static_cast<std::size_t>(side)];
}

/// The storage type of a member of type T.
template <class T> constexpr Storage storageType() {
  if constexpr (std::is_same_v<T, double>)
    return Storage::Double;
  else if constexpr (std::is_same_v<T, int>)
    return Storage::Int;
  else if constexpr (std::is_same_v<T, bool>)
    return Storage::Bool;
  else {
    static_assert(std::is_same_v<T, IkBranch>, "a column member is a double, int, bool or branch");
    return Storage::Branch;
  }
}

/// Bytes from the start of a FrameData to `member` (of one probe frame).
std::size_t offsetIn(const FrameData& probe, const void* member) {
  return static_cast<std::size_t>(static_cast<const unsigned char*>(member) -
                                  reinterpret_cast<const unsigned char*>(&probe));
}
const FrameData& probeFrame() {
  static const FrameData probe{};
  return probe;
}

/// A member's value as the column shows it: a flag as 0/1, a branch as its word.
template <class T> ColumnValue shown(const T& value) {
  if constexpr (std::is_same_v<T, bool>)
    return value ? 1 : 0;
  else if constexpr (std::is_same_v<T, IkBranch>)
    return std::string_view(toString(value));
  else
    return value;
}

// Readers of one member of the frame, of one leg's (the argument is the side), of a joint
// coordinate (the argument is 3·joint + axis); each with the storage it reads.
template <auto Member> ColumnValue frameMember(const FrameData& frame, int) {
  return shown(frame.*Member);
}
template <auto Member> ColumnStorage frameStorage() {
  const FrameData& probe = probeFrame();
  return {storageType<std::remove_cvref_t<decltype(probe.*Member)>>(),
          offsetIn(probe, &(probe.*Member))};
}
template <auto Member> ColumnValue legMember(const FrameData& frame, int side) {
  return shown(legOf(frame, side).*Member);
}
template <auto Member> ColumnStorage legStorage(int side) {
  const FrameData& probe = probeFrame();
  const LegFrame& leg = legOf(probe, side);
  return {storageType<std::remove_cvref_t<decltype(leg.*Member)>>(),
          offsetIn(probe, &(leg.*Member))};
}
ColumnValue jointCoordinate(const FrameData& frame, int coordinate) {
  return frame.joints[static_cast<std::size_t>(coordinate / 3)][coordinate % 3];
}
ColumnStorage jointStorage(int coordinate) {
  const FrameData& probe = probeFrame();
  return {Storage::Double,
          offsetIn(probe, &probe.joints[static_cast<std::size_t>(coordinate / 3)][coordinate % 3])};
}

/// Where a column goes.
enum class Goes { Both, CsvOnly, FieldsOnly, FieldsHereCsvLast };

class TableBuilder {
public:
  void add(std::string name, std::string unit, std::string meaning, ColumnKind kind, Goes goes,
           Reader read, ColumnStorage storage, int argument = 0) {
    const bool angle = unit == "degrees"; // the reader gives radians
    FrameColumn column{std::move(name),          std::move(unit),      std::move(meaning), kind,
                       goes != Goes::FieldsOnly, goes != Goes::CsvOnly};
    column.csvLast = goes == Goes::FieldsHereCsvLast;
    column.read = read;
    column.argument = argument;
    column.angle = angle;
    column.storage = storage;
    columns.push_back(std::move(column));
  }
  /// A column that shows one member of the frame.
  template <auto Member>
  void addMember(std::string name, std::string unit, std::string meaning, ColumnKind kind,
                 Goes goes) {
    add(std::move(name), std::move(unit), std::move(meaning), kind, goes, frameMember<Member>,
        frameStorage<Member>());
  }
  /// `<stem>_r<suffix>` and `<stem>_l<suffix>`, right leg first, showing a leg's member.
  template <auto Member>
  void addLegs(const std::string& stem, const std::string& suffix, const std::string& unit,
               const std::string& meaning, ColumnKind kind, Goes goes) {
    addLeg<Member>(stem, suffix, kRight, unit, meaning, kind, goes);
    addLeg<Member>(stem, suffix, kLeft, unit, meaning, kind, goes);
  }
  template <auto Member>
  void addLeg(const std::string& stem, const std::string& suffix, int side, const std::string& unit,
              const std::string& meaning, ColumnKind kind, Goes goes) {
    add(stem + (side == kRight ? "_r" : "_l") + suffix, unit,
        (side == kRight ? "right leg: " : "left leg: ") + meaning, kind, goes, legMember<Member>,
        legStorage<Member>(side), side);
  }

  std::vector<FrameColumn> columns;
};

std::vector<FrameColumn> buildTable() {
  using K = ColumnKind;
  TableBuilder t;
  t.addMember<&FrameData::frame>("frame", "", "frame number, from 0", K::Integer, Goes::Both);
  // The frame files carry the time as their first field array, TimeValue (ParaView's name).
  t.addMember<&FrameData::time>("time", "seconds", "time since the start", K::Real, Goes::CsvOnly);
  t.addMember<&FrameData::state>("state", "",
                                 "the model's state: 0 rest or turn, 1–6 as in the paper",
                                 K::Integer, Goes::Both);
  t.addMember<&FrameData::cycle>(
      "cycle", "", "walking cycle: 0 before the first step, then 1, 2, … over the whole run",
      K::Integer, Goes::FieldsOnly);
  t.addMember<&FrameData::cyclePercent>("cycle_percent", "%",
                                        "progress through the current cycle's States 1–6, 0–100",
                                        K::Real, Goes::Both);
  t.addMember<&FrameData::direction>("direction", "", "+1 walking toward +x, −1 toward −x",
                                     K::Integer, Goes::Both);
  t.addMember<&FrameData::heading>("heading_deg", "degrees",
                                   "yaw about +y: 0 faces +x, 180 faces −x", K::Real,
                                   Goes::FieldsOnly);
  const std::string theta = "θ, thigh angle from the downward vertical (+ when the knee is in "
                            "front of the hip)";
  const std::string zeta = "ζ ≥ 0, knee flexion (angle between thigh and shank)";
  for (const int side : {kRight, kLeft}) { // theta_r, zeta_r, theta_l, zeta_l
    t.addLeg<&LegFrame::hipAngle>("theta", "_deg", side, "degrees", theta, K::Real, Goes::Both);
    t.addLeg<&LegFrame::kneeFlexion>("zeta", "_deg", side, "degrees", zeta, K::Real, Goes::Both);
  }
  t.addLegs<&LegFrame::detJ>("detj", "", "square metres", "det J = u·L·sin ζ of the leg's Jacobian",
                             K::Real, Goes::Both);
  t.addLegs<&LegFrame::absSinKnee>("abs_sin_zeta", "", "", "|sin ζ|", K::Real, Goes::FieldsOnly);
  t.addLegs<&LegFrame::singular>("singular", "", "",
                                 "1 when |sin ζ| is below singular_threshold, else 0", K::Integer,
                                 Goes::Both);
  // stance_r/stance_l joined the CSV late: at its end there, in their old place here.
  t.addLegs<&LegFrame::stance>("stance", "", "",
                               "1 when the foot carries the body (planted), else 0", K::Integer,
                               Goes::FieldsHereCsvLast);
  t.addLegs<&LegFrame::branch>(
      "branch", "", "",
      "the inverse-Jacobian formula the solver used this frame: regular or singular", K::Text,
      Goes::CsvOnly);
  for (std::size_t joint = 0; joint < kJointCount; ++joint) {
    const std::string name(kJointNames[joint]);
    for (int axis = 0; axis < 3; ++axis) {
      const char letter = "xyz"[axis];
      const int coordinate = static_cast<int>(3 * joint) + axis;
      t.add(name + "_" + letter, "metres",
            std::string("world ") + letter + " of the " + name + " joint", K::Real, Goes::CsvOnly,
            jointCoordinate, jointStorage(coordinate), coordinate);
    }
  }
  for (const int side : {kRight, kLeft}) { // sigma_min_r, sigma_max_r, sigma_min_l, …
    t.addLeg<&LegFrame::sigmaMin>(
        "sigma_min", "", side, "metres per radian",
        "smaller singular value of the foot Jacobian (→ 0 as the knee straightens)", K::Real,
        Goes::Both);
    t.addLeg<&LegFrame::sigmaMax>("sigma_max", "", side, "metres per radian",
                                  "larger singular value of the foot Jacobian", K::Real,
                                  Goes::Both);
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
