#pragma once
// The progress bar of the long-running commands (export, atlas), on stderr, drawn only when
// the caller enables it (stderr is a terminal and --quiet was not given).

#include <chrono>
#include <cstdint>
#include <string>

namespace gaitscope::app {

/// "atlas [#########.........]  45%  4500/10000 cells  2300 cells/s  2.4 s left" on one
/// stderr line, redrawn at most every 100 ms (and at the end); nothing when disabled.
class ProgressBar {
public:
  ProgressBar(std::string label, std::string unit, bool enabled);
  ~ProgressBar(); ///< ends the line when something was drawn
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  void update(std::int64_t done, std::int64_t total);

private:
  std::string label_, unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point started_, lastDraw_;
};

} // namespace gaitscope::app
