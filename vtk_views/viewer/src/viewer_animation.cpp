#include "gaitscope_viewer/viewer_animation.h"

#include "gaitscope_views/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include "gaitscope_views/offscreen.h"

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
  // vtkOggTheoraWriter picks the container from the name: keep the .ogv extension.
  writeAtomically(target, ".ogv", [&](const fs::path& temporary) {
    vtkNew<vtkOggTheoraWriter> writer;
    writer->SetFileName(temporary.string().c_str());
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
        throw std::runtime_error("the Ogg Theora writer failed at frame " + std::to_string(index));
    }
    writer->End();
    if (writer->GetError())
      throw std::runtime_error("the Ogg Theora writer failed while finishing the file");
  });
}

void writePngSequence(OffscreenScene& scene, std::span<const int> frames, const fs::path& target) {
  const fs::path folder = target.has_filename() ? target : target.parent_path();
  const fs::path temporary = temporaryBeside(folder, "");
  std::error_code error;
  fs::create_directories(temporary, error);
  if (error)
    throw std::runtime_error("cannot create '" + temporary.string() + "': " + error.message());
  try {
    int n = 0;
    for (int index : frames) {
      scene.setFrame(index);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", n++);
      writePngImage(scene.capture(), temporary / name);
    }
    if (fs::exists(folder, error))
      fs::remove(folder, error); // checked empty by parseAnimationTarget
    fs::rename(temporary, folder, error);
    if (error)
      throw std::runtime_error("cannot rename the frames onto '" + folder.string() +
                               "': " + error.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temporary, ignored);
    throw;
  }
}

} // namespace

AnimationTarget parseAnimationTarget(const std::string& text) {
  std::string quoted = "--animation '";
  quoted.append(text).append("': ");
  if (text.empty())
    throw std::invalid_argument(quoted + kAllowed);
  std::error_code error;
  const fs::path path(text);
  if (text.back() == '/' || fs::is_directory(path, error)) {
    const fs::path folder = text.back() == '/' ? path.parent_path() : path;
    if (fs::exists(folder, error) && !fs::is_empty(folder, error))
      throw std::invalid_argument(quoted + "the folder is not empty (give a new or empty folder)");
    const fs::path parent = folder.has_parent_path() ? folder.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, error))
      throw std::invalid_argument(quoted + "the folder '" + parent.string() + "' does not exist");
    return {AnimationFormat::PngSequence, folder};
  }
  if (lower(path.extension().string()) != ".ogv")
    throw std::invalid_argument(quoted + kAllowed);
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, error))
    throw std::invalid_argument(quoted + "the folder '" + parent.string() + "' does not exist");
  return {AnimationFormat::OggTheora, path};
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
    writePngSequence(scene, frames, target.path);
  return static_cast<int>(frames.size());
}

} // namespace gaitscope::views
