#pragma once
// The colour map of the knee's |sin ζ| (skeleton joints, readouts): a warm, bright range
// inside the singular band [0, threshold) and a sharp step to cool colours outside, so a
// singular knee is unmistakable whatever the threshold.

#include <vtkColorTransferFunction.h>
#include <vtkSmartPointer.h>

namespace gaitscope::views::detail {

vtkSmartPointer<vtkColorTransferFunction> makeKneeColourMap(double threshold);
/// Re-places the band edge of an existing map (the live threshold).
void updateKneeColourMap(vtkColorTransferFunction* map, double threshold);

} // namespace gaitscope::views::detail
