// Round trip of an export: every file read back with VTK's own readers and compared with
// the core's frames for the same parameters (positions to 1e-9 m, angles, flags, time).
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <glm/geometric.hpp>

#include "export_test_support.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace fs = std::filesystem;
using namespace gaitscope;
using namespace gaitscope::exporttest;

namespace {

constexpr double kPositionTolerance = 1e-9; // metres
constexpr double kAngleTolerance = 1e-9;    // degrees

std::string frameFile(const char* folder, int frame) {
  char name[64];
  std::snprintf(name, sizeof name, "%s/frame_%06d.vtp", folder, frame);
  return name;
}

bool isLegJoint(std::size_t joint, Side& side) {
  const auto j = static_cast<Joint>(joint);
  if (j == Joint::HipR || j == Joint::KneeR || j == Joint::FootR) {
    side = Side::Right;
    return true;
  }
  if (j == Joint::HipL || j == Joint::KneeL || j == Joint::FootL) {
    side = Side::Left;
    return true;
  }
  return false;
}

} // namespace

TEST(ExportRoundTrip, SkeletonFramesMatchTheCoreFrames) {
  const ExportedWalk& walk = exportedWalk();
  ASSERT_GT(walk.frames.size(), 100u);
  for (const FrameData& frame : walk.frames) {
    SCOPED_TRACE("frame " + std::to_string(frame.frame));
    auto data = readPolyData(walk.folder / frameFile("frames", frame.frame));
    ASSERT_EQ(data->GetNumberOfPoints(), static_cast<vtkIdType>(kJointCount));
    ASSERT_EQ(data->GetPoints()->GetDataType(), VTK_DOUBLE);
    vtkDataArray* jointIds = data->GetPointData()->GetArray("joint_id");
    vtkDataArray* detJ = data->GetPointData()->GetArray("detJ");
    vtkDataArray* singular = data->GetPointData()->GetArray("singular");
    ASSERT_TRUE(jointIds && detJ && singular);
    for (std::size_t joint = 0; joint < kJointCount; ++joint) {
      double p[3];
      data->GetPoint(static_cast<vtkIdType>(joint), p);
      EXPECT_NEAR(p[0], frame.joints[joint].x, kPositionTolerance);
      EXPECT_NEAR(p[1], frame.joints[joint].y, kPositionTolerance);
      EXPECT_NEAR(p[2], frame.joints[joint].z, kPositionTolerance);
      EXPECT_EQ(jointIds->GetTuple1(static_cast<vtkIdType>(joint)), static_cast<double>(joint));
      Side side{};
      if (isLegJoint(joint, side)) {
        EXPECT_EQ(detJ->GetTuple1(static_cast<vtkIdType>(joint)), frame.leg(side).detJ);
        EXPECT_EQ(singular->GetTuple1(static_cast<vtkIdType>(joint)),
                  frame.leg(side).singular ? 1.0 : 0.0);
      } else {
        EXPECT_TRUE(std::isnan(detJ->GetTuple1(static_cast<vtkIdType>(joint))));
      }
    }
    // Bones as lines in kBones order, with their ids.
    ASSERT_EQ(data->GetNumberOfLines(), static_cast<vtkIdType>(kBoneCount));
    vtkDataArray* boneIds = data->GetCellData()->GetArray("bone_id");
    ASSERT_NE(boneIds, nullptr);
    vtkNew<vtkIdList> ends;
    for (std::size_t bone = 0; bone < kBoneCount; ++bone) {
      data->GetCellPoints(static_cast<vtkIdType>(bone), ends);
      ASSERT_EQ(ends->GetNumberOfIds(), 2);
      EXPECT_EQ(ends->GetId(0), static_cast<vtkIdType>(index(kBones[bone][0])));
      EXPECT_EQ(ends->GetId(1), static_cast<vtkIdType>(index(kBones[bone][1])));
      EXPECT_EQ(boneIds->GetTuple1(static_cast<vtkIdType>(bone)), static_cast<double>(bone));
    }
    // Field data: time, counters and both legs' readouts.
    const LegFrame& right = frame.leg(Side::Right);
    const LegFrame& left = frame.leg(Side::Left);
    EXPECT_EQ(fieldValue(data, "TimeValue"), frame.time);
    EXPECT_EQ(fieldValue(data, "frame"), frame.frame);
    EXPECT_EQ(fieldValue(data, "state"), frame.state);
    EXPECT_EQ(fieldValue(data, "cycle_percent"), frame.cyclePercent);
    EXPECT_NEAR(fieldValue(data, "theta_r_deg"), right.hipAngle * kDegreesPerRadian,
                kAngleTolerance);
    EXPECT_NEAR(fieldValue(data, "zeta_r_deg"), right.kneeFlexion * kDegreesPerRadian,
                kAngleTolerance);
    EXPECT_NEAR(fieldValue(data, "theta_l_deg"), left.hipAngle * kDegreesPerRadian,
                kAngleTolerance);
    EXPECT_NEAR(fieldValue(data, "zeta_l_deg"), left.kneeFlexion * kDegreesPerRadian,
                kAngleTolerance);
    EXPECT_EQ(fieldValue(data, "detj_r"), right.detJ);
    EXPECT_EQ(fieldValue(data, "detj_l"), left.detJ);
    EXPECT_EQ(fieldValue(data, "singular_r"), right.singular ? 1.0 : 0.0);
    EXPECT_EQ(fieldValue(data, "singular_l"), left.singular ? 1.0 : 0.0);
    auto* names =
        vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("joint_names"));
    ASSERT_NE(names, nullptr);
    ASSERT_EQ(names->GetNumberOfValues(), static_cast<vtkIdType>(kJointCount));
    for (std::size_t joint = 0; joint < kJointCount; ++joint) {
      EXPECT_EQ(names->GetValue(static_cast<vtkIdType>(joint)), kJointNames[joint]);
    }
  }
}

TEST(ExportRoundTrip, WalkPassesThroughTheSingularBandSoFlagsAreExercised) {
  // Guards the flag comparisons above against a walk that is never singular.
  const ExportedWalk& walk = exportedWalk();
  int singularFrames = 0;
  for (const FrameData& frame : walk.frames) {
    singularFrames += frame.leg(Side::Right).singular ? 1 : 0;
  }
  EXPECT_GT(singularFrames, 0);
  EXPECT_LT(singularFrames, static_cast<int>(walk.frames.size()));
}

TEST(ExportRoundTrip, PvdReferencesEveryFrameWithIncreasingTimesteps) {
  const ExportedWalk& walk = exportedWalk();
  const std::vector<PvdEntry> entries = parsePvd(walk.folder / "gait.pvd");
  ASSERT_EQ(entries.size(), 2 * walk.frames.size()); // skeleton and body per frame
  std::map<int, std::vector<const PvdEntry*>> byPart;
  for (const PvdEntry& entry : entries) {
    byPart[entry.part].push_back(&entry);
    EXPECT_FALSE(fs::path(entry.file).is_absolute()) << entry.file;
    EXPECT_EQ(entry.file.find('\\'), std::string::npos) << entry.file;
    EXPECT_TRUE(fs::is_regular_file(walk.folder / entry.file)) << entry.file;
  }
  ASSERT_EQ(byPart.size(), 2u);
  for (const auto& [part, list] : byPart) {
    SCOPED_TRACE("part " + std::to_string(part));
    ASSERT_EQ(list.size(), walk.frames.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(list[i]->timestep, walk.frames[i].time); // exact: full precision
      if (i > 0) {
        EXPECT_GT(list[i]->timestep, list[i - 1]->timestep);
      }
    }
  }
  // The file's own TimeValue equals the collection's timestep (checked on a sample).
  for (std::size_t i = 0; i < entries.size(); i += 17) {
    auto data = readPolyData(walk.folder / entries[i].file);
    EXPECT_EQ(fieldValue(data, "TimeValue"), entries[i].timestep) << entries[i].file;
  }
}

TEST(ExportRoundTrip, BodySurfacesFollowTheJoints) {
  const ExportedWalk& walk = exportedWalk();
  const double headRadius = walk.parameters.body.headRadius;
  vtkIdType pointCount = -1;
  for (std::size_t i = 0; i < walk.frames.size(); i += 9) {
    const FrameData& frame = walk.frames[i];
    SCOPED_TRACE("frame " + std::to_string(frame.frame));
    auto body = readPolyData(walk.folder / frameFile("body", frame.frame));
    if (pointCount < 0) {
      pointCount = body->GetNumberOfPoints();
    }
    EXPECT_EQ(body->GetNumberOfPoints(), pointCount); // fixed topology
    EXPECT_EQ(fieldValue(body, "TimeValue"), frame.time);
    vtkDataArray* parts = body->GetCellData()->GetArray("part_id");
    vtkDataArray* detJ = body->GetPointData()->GetArray("detJ");
    ASSERT_TRUE(parts && detJ);
    std::set<int> seenParts;
    vtkNew<vtkIdList> ids;
    for (vtkIdType cell = 0; cell < body->GetNumberOfCells(); ++cell) {
      const int part = static_cast<int>(parts->GetTuple1(cell));
      seenParts.insert(part);
      body->GetCellPoints(cell, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
        double p[3];
        body->GetPoint(ids->GetId(k), p);
        const glm::dvec3 point(p[0], p[1], p[2]);
        if (part == static_cast<int>(kBoneCount) + 1) { // head sphere around the head joint
          EXPECT_NEAR(glm::length(point - frame.joint(Joint::Head)), headRadius, 1e-9);
        } else if (part >= 0 && part < static_cast<int>(kBoneCount)) {
          // A tube point is at the tube radius from its bone's axis; legs carry det J.
          const glm::dvec3 a = frame.joint(kBones[part][0]);
          const glm::dvec3 b = frame.joint(kBones[part][1]);
          const glm::dvec3 axis = glm::normalize(b - a);
          const glm::dvec3 along = a + glm::dot(point - a, axis) * axis;
          const double radius = glm::length(point - along);
          EXPECT_GT(radius, 0.01);
          EXPECT_LT(radius, 0.1);
          const std::string_view bone = kBoneNames[part];
          const double value = detJ->GetTuple1(ids->GetId(k));
          if (bone.starts_with("thigh_r") || bone.starts_with("shank_r")) {
            EXPECT_EQ(value, frame.leg(Side::Right).detJ);
          } else if (bone.starts_with("thigh_l") || bone.starts_with("shank_l")) {
            EXPECT_EQ(value, frame.leg(Side::Left).detJ);
          } else {
            EXPECT_TRUE(std::isnan(value));
          }
        }
      }
    }
    // Every bone but the spine (inside the torso box), the torso and the head.
    EXPECT_EQ(seenParts.size(), kBoneCount - 1 + 2);
  }
}

TEST(ExportRoundTrip, DetJFieldIsULSinZetaOverAGridCoveringTheWalk) {
  const ExportedWalk& walk = exportedWalk();
  auto field = readImageData(walk.folder / "detj_field.vti");
  const double u = walk.parameters.upperLegLength;
  const double l = walk.parameters.lowerLegLength;
  const double threshold = walk.parameters.singularThreshold;
  vtkDataArray* detJ = field->GetPointData()->GetArray("detJ");
  vtkDataArray* absSin = field->GetPointData()->GetArray("abs_sin_zeta");
  vtkDataArray* singular = field->GetPointData()->GetArray("singular");
  ASSERT_TRUE(detJ && absSin && singular);
  ASSERT_GT(field->GetNumberOfPoints(), 1000);
  int singularPoints = 0;
  for (vtkIdType id = 0; id < field->GetNumberOfPoints(); ++id) {
    double p[3];
    field->GetPoint(id, p); // (θ°, ζ°, 0)
    const double zeta = p[1] / kDegreesPerRadian;
    EXPECT_NEAR(detJ->GetTuple1(id), u * l * std::sin(zeta), 1e-12); // eq. 6
    EXPECT_NEAR(absSin->GetTuple1(id), std::abs(std::sin(zeta)), 1e-12);
    const bool expectSingular = std::abs(std::sin(zeta)) < threshold;
    if (std::abs(std::abs(std::sin(zeta)) - threshold) > 1e-12) {
      EXPECT_EQ(singular->GetTuple1(id), expectSingular ? 1.0 : 0.0) << "zeta " << p[1];
    }
    singularPoints += singular->GetTuple1(id) != 0.0 ? 1 : 0;
    EXPECT_EQ(p[2], 0.0);
  }
  EXPECT_GT(singularPoints, 0);
  double bounds[6];
  field->GetBounds(bounds);
  for (const FrameData& frame : walk.frames) {
    for (const LegFrame& leg : frame.legs) {
      EXPECT_GE(leg.hipAngle * kDegreesPerRadian, bounds[0]);
      EXPECT_LE(leg.hipAngle * kDegreesPerRadian, bounds[1]);
      EXPECT_GE(leg.kneeFlexion * kDegreesPerRadian, bounds[2]);
      EXPECT_LE(leg.kneeFlexion * kDegreesPerRadian, bounds[3]);
    }
  }
}

TEST(ExportRoundTrip, TrajectoryIsEachLegsThetaZetaPath) {
  const ExportedWalk& walk = exportedWalk();
  auto trajectory = readPolyData(walk.folder / "trajectory.vtp");
  const auto frames = static_cast<vtkIdType>(walk.frames.size());
  ASSERT_EQ(trajectory->GetNumberOfLines(), 2);
  ASSERT_EQ(trajectory->GetNumberOfPoints(), 2 * frames);
  vtkDataArray* frameIds = trajectory->GetPointData()->GetArray("frame");
  vtkDataArray* times = trajectory->GetPointData()->GetArray("time");
  vtkDataArray* singular = trajectory->GetPointData()->GetArray("singular");
  vtkDataArray* sides = trajectory->GetCellData()->GetArray("side");
  ASSERT_TRUE(frameIds && times && singular && sides);
  vtkNew<vtkIdList> ids;
  for (int side = 0; side < 2; ++side) {
    EXPECT_EQ(sides->GetTuple1(side), side);
    trajectory->GetCellPoints(side, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), frames);
    for (vtkIdType i = 0; i < frames; ++i) {
      const FrameData& frame = walk.frames[static_cast<std::size_t>(i)];
      const LegFrame& leg = frame.legs[side];
      const vtkIdType id = ids->GetId(i);
      double p[3];
      trajectory->GetPoint(id, p);
      EXPECT_NEAR(p[0], leg.hipAngle * kDegreesPerRadian, kAngleTolerance);
      EXPECT_NEAR(p[1], leg.kneeFlexion * kDegreesPerRadian, kAngleTolerance);
      EXPECT_EQ(p[2], 0.0);
      EXPECT_EQ(frameIds->GetTuple1(id), frame.frame);
      EXPECT_EQ(times->GetTuple1(id), frame.time);
      EXPECT_EQ(singular->GetTuple1(id), leg.singular ? 1.0 : 0.0);
    }
  }
}
