#include "progress_bar.h"

#include <algorithm>
#include <cstdio>

namespace gaitscope::app {

ProgressBar::ProgressBar(std::string label, std::string unit, bool enabled)
    : label_(std::move(label)), unit_(std::move(unit)), enabled_(enabled),
      started_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  if (drawn_)
    std::fputc('\n', stderr);
}

void ProgressBar::update(std::int64_t done, std::int64_t total) {
  if (!enabled_)
    return;
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && done < total && now - lastDraw_ < std::chrono::milliseconds(100))
    return;
  lastDraw_ = now;
  drawn_ = true;
  constexpr int kWidth = 30;
  const double fraction = total > 0 ? std::clamp(double(done) / double(total), 0.0, 1.0) : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  const double seconds = std::chrono::duration<double>(now - started_).count();
  const double rate = seconds > 0.0 ? double(done) / seconds : 0.0;
  char timing[96] = "";
  if (rate > 0.0)
    std::snprintf(timing, sizeof timing, "  %.0f %s/s  %.1f s left", rate, unit_.c_str(),
                  double(total - done) / rate);
  std::fprintf(stderr, "\r%s [%s] %3d%%  %lld/%lld %s%s\033[K", label_.c_str(), bar.c_str(),
               static_cast<int>(fraction * 100.0), static_cast<long long>(done),
               static_cast<long long>(total), unit_.c_str(), timing);
  std::fflush(stderr);
}

} // namespace gaitscope::app
