#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace gouge::cli {

ProgressDisplay::ProgressDisplay(bool quiet) : tty_(isatty(STDERR_FILENO) == 1), quiet_(quiet) {}

std::string format_duration(double s) {
  if (s < 0 || !std::isfinite(s)) return "?";
  char buf[64];
  long t = std::lround(s);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%.1fs", s);
  return buf;
}

void ProgressDisplay::operator()(const Progress& p) {
  if (quiet_) return;
  std::string live = p.live_name.empty() ? "" : "  " + p.live_name + " " + std::to_string(p.live_value);
  if (!p.live_name.empty()) {
    char b[64];
    std::snprintf(b, sizeof b, "%.4g", p.live_value);
    live = "  " + p.live_name + " " + b;
  }
  if (tty_) {
    const int width = 30;
    int filled = static_cast<int>(p.fraction * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar += std::string(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(stderr, "\r[%s] %5.1f%%  step %lld  ETA %s%s\033[K", bar.c_str(), 100 * p.fraction,
                 static_cast<long long>(p.step), format_duration(p.eta_seconds).c_str(), live.c_str());
    if (p.final) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "progress %5.1f%%  step %lld  t %.6g s  wall %s  ETA %s%s\n", 100 * p.fraction,
                 static_cast<long long>(p.step), p.time, format_duration(p.wall_seconds).c_str(),
                 format_duration(p.eta_seconds).c_str(), live.c_str());
  }
  std::fflush(stderr);
}

}  // namespace gouge::cli
