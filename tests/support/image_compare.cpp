#include "image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <vtkImageData.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "gaitscope_views/offscreen.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;

namespace gaitscope::testing {
namespace {

namespace fs = std::filesystem;

fs::path baselinePath(const std::string& name) {
  return fs::path(GAITSCOPE_SOURCE_DIR) / "tests" / "baselines" / (name + ".png");
}

fs::path failureFolder() {
  return fs::path(GAITSCOPE_BINARY_DIR) / "image_failures";
}

bool updatingBaselines() {
  const char* flag = std::getenv("GAITSCOPE_UPDATE_BASELINES");
  return flag && std::string(flag) == "1";
}

/// Writes the rendered image and a x10 difference next to each other; returns their paths.
std::string keepFailure(vtkImageData* image, vtkImageData* difference, const std::string& name) {
  std::error_code error;
  fs::create_directories(failureFolder(), error);
  const fs::path rendered = failureFolder() / (name + ".png");
  const fs::path diff = failureFolder() / (name + ".diff.png");
  std::ostringstream paths;
  try {
    views::writePngImage(image, rendered);
    paths << "\n  rendered:   " << rendered.string();
    if (difference) {
      vtkNew<vtkImageData> amplified;
      amplified->DeepCopy(difference);
      auto* pixels = static_cast<unsigned char*>(amplified->GetScalarPointer());
      const vtkIdType count =
          amplified->GetNumberOfPoints() * amplified->GetNumberOfScalarComponents();
      for (vtkIdType i = 0; i < count; ++i)
        pixels[i] = static_cast<unsigned char>(std::min(255, 10 * pixels[i]));
      views::writePngImage(amplified, diff);
      paths << "\n  difference: " << diff.string();
    }
  } catch (const std::exception& e) {
    paths << "\n  (could not keep the failure images: " << e.what() << ")";
  }
  return paths.str();
}

} // namespace

::testing::AssertionResult matchesBaseline(vtkImageData* image, const std::string& name) {
  const fs::path baseline = baselinePath(name);
  if (updatingBaselines()) {
    views::writePngImage(image, baseline);
    std::cout << "[baseline] wrote " << baseline.string() << " -- look at it before committing\n";
    return ::testing::AssertionSuccess();
  }
  std::error_code error;
  if (!fs::exists(baseline, error))
    return ::testing::AssertionFailure()
           << "missing baseline " << baseline.string()
           << " (generate with GAITSCOPE_UPDATE_BASELINES=1 and look at it)"
           << keepFailure(image, nullptr, name);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(baseline.string().c_str());
  reader->Update();
  vtkImageData* expected = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || expected->GetNumberOfPoints() == 0)
    return ::testing::AssertionFailure()
           << "unreadable baseline " << baseline.string() << keepFailure(image, nullptr, name);
  int wanted[3], got[3];
  expected->GetDimensions(wanted);
  image->GetDimensions(got);
  if (wanted[0] != got[0] || wanted[1] != got[1] ||
      expected->GetNumberOfScalarComponents() != image->GetNumberOfScalarComponents())
    return ::testing::AssertionFailure()
           << "size/components differ from the baseline: rendered " << got[0] << "x" << got[1]
           << "x" << image->GetNumberOfScalarComponents() << ", baseline " << wanted[0] << "x"
           << wanted[1] << "x" << expected->GetNumberOfScalarComponents()
           << keepFailure(image, nullptr, name);

  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(image);
  difference->SetImageData(expected);
  difference->SetThreshold(kChannelTolerance);
  difference->AllowShiftOn();
  difference->AveragingOn();
  difference->Update();
  const double thresholded = difference->GetThresholdedError();
  if (thresholded <= kMaxThresholdedError)
    return ::testing::AssertionSuccess() << name << ": thresholded error " << thresholded;
  return ::testing::AssertionFailure()
         << name << " differs from " << baseline.string() << ": thresholded error " << thresholded
         << " > " << kMaxThresholdedError << " (raw error " << difference->GetError() << ")"
         << keepFailure(image, difference->GetOutput(), name);
}

::testing::AssertionResult displayAvailableForTests() {
  std::string why;
  if (views::displayAvailable(&why))
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "needs an X display (" << why
         << "); run under xvfb-run -a -s \"-screen 0 1280x1024x24 -noreset\"";
}

} // namespace gaitscope::testing
