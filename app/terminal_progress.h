#pragma once
// What long-running commands share at the terminal: a progress bar on stderr (only when it
// is a terminal) and Ctrl-C / SIGTERM turned into a clean abort.

#include <chrono>
#include <csignal>
#include <cstdint>
#include <string>

namespace gaitscope::app {

/// "atlas [#########.........]  45%  4500/10000 cells  2300 cells/s  2.4 s left" on one
/// stderr line, redrawn at most every 100 ms; nothing when disabled.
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

/// SIGINT/SIGTERM handlers for the guard's lifetime (the old ones restored after); a signal
/// the parent ignores (nohup, background jobs of scripts) stays ignored.
class InterruptGuard {
public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The signal received since the guard was made, or 0.
  static int signalReceived();

private:
  void (*oldInt_)(int) = SIG_DFL;
  void (*oldTerm_)(int) = SIG_DFL;
};

} // namespace gaitscope::app
