#pragma once
// The axes of the atlas heat map: ticks and value labels at cell centres, named by key and
// unit. Labels read values of the grid (every k-th, as many as fit: atlasLabelIndices), so
// a label always sits on the cell it names. Laid out like PlotAxes: layout() says the room
// the labels need outside the map, setWorldPerPixel() picks the labels once the camera is
// framed.

#include <array>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "gaitscope/sweep/atlas.h"

class vtkActor2D;
class vtkPolyData;
class vtkRenderer;
class vtkTextActor;

namespace gaitscope::views::detail {

class AtlasAxes {
public:
  /// Axes of the map [0, width] × [0, height] (world) whose x cells are `x`'s values and y
  /// cells `y`'s (null: a strip without a y axis). Adds its props to `renderer`.
  AtlasAxes(vtkRenderer* renderer, const sweep::SweepAxis& x, const sweep::SweepAxis* y,
            double width, double height);
  ~AtlasAxes();
  AtlasAxes(const AtlasAxes&) = delete;
  AtlasAxes& operator=(const AtlasAxes&) = delete;

  /// Room the axes need outside the map, pixels.
  struct Margins {
    int left = 0, bottom = 0, right = 0, top = 0;
  };
  /// Sets the label and title fonts (pixels); returns the margins they need.
  Margins layout(int labelFont, int titleFont);
  /// After the camera is framed: labels as many values as fit at this scale and draws
  /// their ticks.
  void setWorldPerPixel(double worldPerPixel);

  /// A value label: its world anchor (a cell centre on the map's edge) and its text.
  struct Label {
    bool xAxis;
    double worldX, worldY;
    std::string text;
  };
  std::vector<Label> labels() const;
  /// Every text actor with text (labels and titles).
  std::vector<vtkTextActor*> textActors() const;

private:
  struct Axis;
  void place(Axis& axis, const std::vector<int>& indices);
  void rebuildTicks();
  vtkRenderer* renderer_;
  double worldPerPixel_ = 0.0;
  int labelFont_ = 10;
  std::vector<Axis> axes_; // x, then y when there is one
  vtkSmartPointer<vtkPolyData> ticks_;
  vtkSmartPointer<vtkActor2D> tickActor_;
};

} // namespace gaitscope::views::detail
