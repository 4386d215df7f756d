#pragma once
/// @file viewer_animation.h
/// Animation export for `gaitscope render --animation`: an Ogg Theora video (VTK's
/// vtkOggTheoraWriter) or a numbered PNG sequence, at the walk's own frame rate.

#include <filesystem>
#include <span>
#include <string>

namespace gaitscope::views {

class OffscreenScene;

enum class AnimationFormat {
  OggTheora,  ///< FILE.ogv
  PngSequence ///< DIR/ with frame_00000.png, frame_00001.png, … in playing order
};

struct AnimationTarget {
  AnimationFormat format = AnimationFormat::OggTheora;
  std::filesystem::path path;
  bool replace = false; ///< PNG sequence: a non-empty folder may be replaced (--force)
};

/// Reads --animation's value: a name ending in .ogv (its folder must exist; an existing file
/// is replaced, a device or FIFO written directly), or a folder ending in '/' (new or empty,
/// or with `replace` any existing folder; never a file). Throws std::invalid_argument
/// naming the value and what is allowed.
AnimationTarget parseAnimationTarget(const std::string& text, bool replace = false);

/// Video frames per second when every `step`-th frame of a walk with time step `dt` seconds
/// is shown: 1 / (dt · step), rounded, at least 1 (so the video plays in real time).
int animationFrameRate(double dt, int step);

/// Renders `frames` (indices into the scene's walk) in order and writes them to `target`.
/// Nothing partial is left behind: the video is an OutputFile (a temporary beside the target,
/// every write checked, renamed at the end), the PNG sequence an OutputFolder. Returns the
/// number of frames written; throws std::runtime_error (OutputWriteError, ...) on failure.
int writeAnimation(OffscreenScene& scene, std::span<const int> frames,
                   const AnimationTarget& target, int framesPerSecond);

} // namespace gaitscope::views
