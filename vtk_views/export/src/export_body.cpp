#include "export_body.h"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSphereSource.h>

#include "export_skeleton.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;

namespace gaitscope::views::exporting {

namespace {

constexpr int kTubeSides = 12;
constexpr int kHeadThetaResolution = 16;
constexpr int kHeadPhiResolution = 12;

/// The leg whose Jacobian a bone belongs to (thigh and shank only).
bool legOfBone(std::size_t bone, Side& side) {
  const Joint distal = kBones[bone][1];
  if (distal == Joint::KneeR || distal == Joint::FootR) {
    side = Side::Right;
    return true;
  }
  if (distal == Joint::KneeL || distal == Joint::FootL) {
    side = Side::Left;
    return true;
  }
  return false;
}

/// Two unit vectors perpendicular to `axis` and to each other.
std::array<glm::dvec3, 2> perpendicularFrame(glm::dvec3 axis) {
  const double length = glm::length(axis);
  axis = length > 1e-12 ? axis / length : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 helper =
      std::abs(axis.z) < 0.9 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(1.0, 0.0, 0.0);
  const glm::dvec3 first = glm::normalize(glm::cross(axis, helper));
  return {first, glm::cross(axis, first)};
}

} // namespace

double boneTubeRadius(std::size_t bone) {
  const std::string_view name = kBoneNames[bone];
  if (name == "spine") {
    return 0.0;
  }
  if (name.starts_with("thigh")) {
    return 0.065;
  }
  if (name.starts_with("shank")) {
    return 0.05;
  }
  if (name.starts_with("arm")) {
    return 0.04;
  }
  return 0.035; // pelvis-hip, neck, clavicles
}

BodySurfaces::BodySurfaces(const BodyDimensions& body) : body_(body) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> partIds;
  partIds->SetName("part_id");
  vtkIdType nextPoint = 0;

  // Tubes: two rings of kTubeSides points, side quads and two capping polygons.
  for (std::size_t bone = 0; bone < kBoneCount; ++bone) {
    if (boneTubeRadius(bone) <= 0.0) {
      continue;
    }
    tubes_.push_back({bone, nextPoint});
    for (int side = 0; side < kTubeSides; ++side) {
      const vtkIdType next = (side + 1) % kTubeSides;
      const vtkIdType quad[4] = {nextPoint + side, nextPoint + next, nextPoint + kTubeSides + next,
                                 nextPoint + kTubeSides + side};
      polys->InsertNextCell(4, quad);
      partIds->InsertNextValue(static_cast<int>(bone));
    }
    std::array<vtkIdType, kTubeSides> proximalCap{};
    std::array<vtkIdType, kTubeSides> distalCap{};
    for (int side = 0; side < kTubeSides; ++side) {
      proximalCap[side] = nextPoint + (kTubeSides - 1 - side);
      distalCap[side] = nextPoint + kTubeSides + side;
    }
    polys->InsertNextCell(kTubeSides, proximalCap.data());
    polys->InsertNextCell(kTubeSides, distalCap.data());
    partIds->InsertNextValue(static_cast<int>(bone));
    partIds->InsertNextValue(static_cast<int>(bone));
    nextPoint += 2 * kTubeSides;
  }

  // Torso box: corner index = 4·up + 2·right + forward (each 0 or 1).
  torsoFirstPoint_ = nextPoint;
  const std::array<std::array<vtkIdType, 4>, 6> faces = {
      {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}}};
  for (const auto& face : faces) {
    const vtkIdType quad[4] = {torsoFirstPoint_ + face[0], torsoFirstPoint_ + face[1],
                               torsoFirstPoint_ + face[2], torsoFirstPoint_ + face[3]};
    polys->InsertNextCell(4, quad);
    partIds->InsertNextValue(kTorsoPartId);
  }
  nextPoint += 8;

  // Head: a unit sphere's topology, scaled and moved each frame.
  headFirstPoint_ = nextPoint;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(kHeadThetaResolution);
  sphere->SetPhiResolution(kHeadPhiResolution);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION); // float is 1e-8 off
  sphere->Update();
  vtkPolyData* sphereData = sphere->GetOutput();
  for (vtkIdType i = 0; i < sphereData->GetNumberOfPoints(); ++i) {
    double p[3];
    sphereData->GetPoint(i, p);
    unitSphere_.insert(unitSphere_.end(), {p[0], p[1], p[2]});
  }
  vtkCellArray* spherePolys = sphereData->GetPolys();
  spherePolys->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  while (spherePolys->GetNextCell(count, ids)) {
    std::vector<vtkIdType> shifted(ids, ids + count);
    for (auto& id : shifted) {
      id += headFirstPoint_;
    }
    polys->InsertNextCell(count, shifted.data());
    partIds->InsertNextValue(kHeadPartId);
  }
  nextPoint += sphereData->GetNumberOfPoints();

  points->SetNumberOfPoints(nextPoint);
  polyData_->SetPoints(points);
  polyData_->SetPolys(polys);
  polyData_->GetCellData()->AddArray(partIds);

  vtkNew<vtkDoubleArray> detJ;
  detJ->SetName(arrays::kDetJ);
  detJ->SetNumberOfTuples(nextPoint);
  vtkNew<vtkIntArray> singular;
  singular->SetName(arrays::kSingular);
  singular->SetNumberOfTuples(nextPoint);
  polyData_->GetPointData()->AddArray(detJ);
  polyData_->GetPointData()->AddArray(singular);
  polyData_->GetPointData()->SetActiveScalars(arrays::kDetJ);
}

void BodySurfaces::update(const FrameData& frame) {
  vtkPoints* points = polyData_->GetPoints();
  auto* detJ = vtkDoubleArray::SafeDownCast(polyData_->GetPointData()->GetArray(arrays::kDetJ));
  auto* singular =
      vtkIntArray::SafeDownCast(polyData_->GetPointData()->GetArray(arrays::kSingular));
  const double notALeg = std::numeric_limits<double>::quiet_NaN();
  auto setReadout = [&](vtkIdType first, vtkIdType count, double detValue, int flag) {
    for (vtkIdType i = first; i < first + count; ++i) {
      detJ->SetValue(i, detValue);
      singular->SetValue(i, flag);
    }
  };

  for (const Tube& tube : tubes_) {
    const glm::dvec3 start = frame.joint(kBones[tube.bone][0]);
    const glm::dvec3 end = frame.joint(kBones[tube.bone][1]);
    const auto [across, around] = perpendicularFrame(end - start);
    const double radius = boneTubeRadius(tube.bone);
    for (int side = 0; side < kTubeSides; ++side) {
      const double angle = 2.0 * std::numbers::pi * side / kTubeSides;
      const glm::dvec3 offset = radius * (std::cos(angle) * across + std::sin(angle) * around);
      const glm::dvec3 a = start + offset;
      const glm::dvec3 b = end + offset;
      points->SetPoint(tube.firstPoint + side, a.x, a.y, a.z);
      points->SetPoint(tube.firstPoint + kTubeSides + side, b.x, b.y, b.z);
    }
    Side side{};
    if (legOfBone(tube.bone, side)) {
      const LegFrame& leg = frame.leg(side);
      setReadout(tube.firstPoint, 2 * kTubeSides, leg.detJ, leg.singular ? 1 : 0);
    } else {
      setReadout(tube.firstPoint, 2 * kTubeSides, notALeg, 0);
    }
  }

  // Torso box from the pelvis to the neck, facing the heading.
  const glm::dvec3 pelvis = frame.joint(Joint::Pelvis);
  const glm::dvec3 neck = frame.joint(Joint::Neck);
  glm::dvec3 up = neck - pelvis;
  up = glm::length(up) > 1e-12 ? glm::normalize(up) : glm::dvec3(0.0, 1.0, 0.0);
  glm::dvec3 right(std::sin(frame.heading), 0.0, std::cos(frame.heading));
  right = glm::normalize(right - glm::dot(right, up) * up);
  const glm::dvec3 forward = glm::cross(up, right);
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 base = (corner & 4) ? neck : pelvis;
    const double lateral = ((corner & 2) ? 0.5 : -0.5) * body_.torsoWidth;
    const double depth = ((corner & 1) ? 0.5 : -0.5) * body_.torsoDepth;
    const glm::dvec3 p = base + lateral * right + depth * forward;
    points->SetPoint(torsoFirstPoint_ + corner, p.x, p.y, p.z);
  }
  setReadout(torsoFirstPoint_, 8, notALeg, 0);

  const glm::dvec3 head = frame.joint(Joint::Head); // the head sphere's centre
  const auto headPoints = static_cast<vtkIdType>(unitSphere_.size() / 3);
  for (vtkIdType i = 0; i < headPoints; ++i) {
    points->SetPoint(headFirstPoint_ + i, head.x + body_.headRadius * unitSphere_[3 * i],
                     head.y + body_.headRadius * unitSphere_[3 * i + 1],
                     head.z + body_.headRadius * unitSphere_[3 * i + 2]);
  }
  setReadout(headFirstPoint_, headPoints, notALeg, 0);

  points->Modified();
  detJ->Modified();
  singular->Modified();
  setFrameFieldData(polyData_, frame);
  polyData_->Modified();
}

} // namespace gaitscope::views::exporting
