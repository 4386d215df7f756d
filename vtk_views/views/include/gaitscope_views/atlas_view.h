#pragma once
/// @file atlas_view.h
/// A parameter atlas as a heat map: one metric over the first two swept keys (one slice of
/// a 3-D atlas), infeasible cells grey with the feasibility boundary drawn, cells whose walk
/// did not complete crossed, axes named by key and unit, a colour bar in the metric's unit,
/// and a ring where a configuration lies.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "gaitscope/params/parameters.h"
#include "gaitscope/sweep/atlas_table.h"
#include "gaitscope_views/view.h"

class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views {

/// Shows an atlas, not a walk: it ignores the walk calls of View.
class AtlasView : public View {
public:
  /// `atlas` must outlive the view. `slice` is the index along each swept key beyond the
  /// first two (ignored for the others). Throws AtlasUsageError for an unknown metric.
  AtlasView(const sweep::AtlasTable& atlas, std::string_view metric, sweep::AtlasSlice slice = {});
  ~AtlasView();
  AtlasView(const AtlasView&) = delete;
  AtlasView& operator=(const AtlasView&) = delete;

  /// The slice that holds `parameters`' values of the keys beyond the first two (nearest,
  /// clamped; 0 for keys not swept).
  static sweep::AtlasSlice sliceOf(const sweep::AtlasTable& atlas,
                                  const params::GaitParameters& parameters);

  vtkRenderer* renderer() const;
  std::vector<vtkRenderer*> renderers() const override { return {renderer()}; }
  const sweep::AtlasTable& atlas() const;
  const sweep::AtlasMetric& metric() const;
  sweep::AtlasSlice slice() const;
  /// Moves the ring to where `parameters` lie; hidden when they lie outside the atlas (or off
  /// the shown slice).
  void setCurrentParameters(const params::GaitParameters& parameters);
  bool markerVisible() const;
  glm::dvec2 markerPosition() const; ///< world coordinates

  /// The cell of the shown slice under world (x, y), or nullopt (picking).
  std::optional<std::int64_t> cellAt(double x, double y) const;
  /// World centre of a cell of the shown slice.
  glm::dvec2 cellCentre(std::int64_t cell) const;

  // Pipeline facts for tests.
  /// RGB of a cell of the shown slice in the heat map's image.
  std::array<unsigned char, 3> cellColour(std::int64_t cell) const;
  /// Line segments drawn between feasible and infeasible neighbours.
  int boundarySegmentCount() const;
  /// Cells marked as not completed (feasible, the walk stopped).
  int incompleteMarkCount() const;
  /// The colour bar's range: the metric's finite values over the whole atlas, or, when they
  /// are all one value, a little either side of it (not below 0 for a value that is not).
  std::array<double, 2> colourRange() const;
  /// The colour bar's value labels, bottom to top (one for a metric with one value).
  std::vector<std::string> colourBarLabels() const;
  /// A value label of an axis: where it is anchored (world, on the map's bottom or left
  /// edge) and its text, a value of that swept key. Valid after a render.
  struct AxisLabel {
    bool horizontal; ///< on the x axis (the first key), else the y axis (the second)
    glm::dvec2 world;
    std::string text;
  };
  std::vector<AxisLabel> axisLabels() const;
  /// Every text of the view: title, notes, axis labels and titles, colour bar.
  std::vector<vtkTextActor*> textActors() const override;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace gaitscope::views
