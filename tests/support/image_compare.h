#pragma once
// Image regression for the view tests: compares a rendered image with
// tests/baselines/<name>.png using vtkImageDifference.
//
// Threshold (documented in docs/views.md): each channel may differ by kChannelTolerance
// (of 255) after vtkImageDifference's one-pixel shift and 3x3 averaging allowances; the
// excess over that tolerance, summed over all pixels and normalised to 0..1 per pixel
// (vtkImageDifference::GetThresholdedError), must not exceed kMaxThresholdedError, i.e. the
// equivalent of that many completely wrong pixels.
//
// A missing or unreadable baseline is a failure. On failure the rendered image and a x10
// amplified difference image are written to <build>/image_failures/<name>.png and
// <name>.diff.png, and their paths are printed. GAITSCOPE_UPDATE_BASELINES=1 writes the
// rendered image as the new baseline instead of comparing (look at it before committing).

#include <string>

#include <gtest/gtest.h>

class vtkImageData;

namespace gaitscope::testing {

inline constexpr int kChannelTolerance = 16;
inline constexpr double kMaxThresholdedError = 10.0;

/// Passes when an X display is available (rendering tests need one: VTK 9.1 here renders
/// offscreen only through X); else fails saying how to run the test.
::testing::AssertionResult displayAvailableForTests();

/// Passes when `image` matches tests/baselines/<name>.png (see the file comment).
::testing::AssertionResult matchesBaseline(vtkImageData* image, const std::string& name);

} // namespace gaitscope::testing
