#include "gaitscope_viewer/viewer_animation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include "gaitscope/io/output_target.h"
#include "gaitscope_views/offscreen.h"
#include "gaitscope_views/vtk_messages.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::sweep;
using namespace gaitscope::io;

namespace gaitscope::views {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string text) {
  for (char& c : text)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

const std::string kAllowed = "expected FILE.ogv (Ogg Theora video) or a folder DIR/ for a PNG "
                             "sequence";

void writeVideo(OffscreenScene& scene, std::span<const int> frames, const fs::path& target,
                int framesPerSecond) {
  // vtkOggTheoraWriter does not check its own writes: it writes into the pipe of an
  // OutputFile, which checks every write and replaces the target only when complete.
  OutputFile video(target);
  VtkMessageCapture messages;
  const auto failed = [&](const std::string& what) {
    return std::runtime_error(what + (messages.last().empty() ? "" : ": " + messages.last()));
  };
  video.writeThrough([&](const fs::path& name) {
    vtkNew<vtkOggTheoraWriter> writer;
    writer->SetFileName(name.string().c_str());
    writer->SetRate(framesPerSecond);
    writer->SetQuality(2); // the best of 0..2: thin bones and text stay legible
    writer->SetSubsampling(0);
    bool started = false;
    for (int index : frames) {
      scene.setFrame(index);
      vtkSmartPointer<vtkImageData> image = scene.capture(); // RGB, the same size every frame
      writer->SetInputData(image);
      if (!started) {
        writer->Start();
        started = true;
      }
      writer->Write();
      if (writer->GetError())
        throw failed("the Ogg Theora writer failed at frame " + std::to_string(index));
    }
    writer->End(); // closes the file
    if (writer->GetError())
      throw failed("the Ogg Theora writer failed while finishing the file");
  });
  video.commit();
}

void writePngSequence(OffscreenScene& scene, std::span<const int> frames, const fs::path& target,
                      bool replace) {
  OutputFolder folder(target, replace ? ExistingFolder::Replace : ExistingFolder::ReplaceIfEmpty);
  int n = 0;
  for (int index : frames) {
    scene.setFrame(index);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", n++);
    OutputFile file = OutputFile::insideTemporaryFolder(folder.path() / name);
    file.write(encodePng(scene.capture()));
    file.commit();
  }
  if (const std::string warning = folder.commit(); !warning.empty())
    throw std::runtime_error(warning);
}

} // namespace

AnimationTarget parseAnimationTarget(const std::string& text, bool replace) {
  std::string quoted = "--animation '";
  quoted.append(text).append("': ");
  if (text.empty())
    throw std::invalid_argument(quoted + kAllowed);
  std::error_code error;
  const fs::path path(text);
  if (text.back() == '/' || fs::is_directory(path, error)) {
    const fs::path folder = text.back() == '/' ? path.parent_path() : path;
    try {
      checkOutputFolder(folder, replace ? ExistingFolder::Replace : ExistingFolder::ReplaceIfEmpty);
    } catch (const OutputTargetError& e) {
      const bool forceWouldDo = e.remedy() == OutputTargetError::Remedy::AllowReplacing;
      throw std::invalid_argument("--animation " + std::string(e.what()) +
                                  (forceWouldDo ? "; pass --force to replace it" : ""));
    }
    return {AnimationFormat::PngSequence, folder, replace};
  }
  if (lower(path.extension().string()) != ".ogv")
    throw std::invalid_argument(quoted + kAllowed);
  try {
    resolveOutput(path); // a missing folder, a folder named like a video, ...
  } catch (const OutputTargetError& e) {
    throw std::invalid_argument("--animation " + std::string(e.what()));
  }
  return {AnimationFormat::OggTheora, path, replace};
}

int animationFrameRate(double dt, int step) {
  return std::max(1, static_cast<int>(std::lround(1.0 / (dt * std::max(1, step)))));
}

int writeAnimation(OffscreenScene& scene, std::span<const int> frames,
                   const AnimationTarget& target, int framesPerSecond) {
  if (frames.empty())
    throw std::runtime_error("no frames to write");
  if (target.format == AnimationFormat::OggTheora)
    writeVideo(scene, frames, target.path, framesPerSecond);
  else
    writePngSequence(scene, frames, target.path, target.replace);
  return static_cast<int>(frames.size());
}

} // namespace gaitscope::views
