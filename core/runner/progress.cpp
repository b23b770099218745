#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace gouge::cli {

ProgressDisplay::ProgressDisplay(bool quiet, bool json) : tty_(isatty(STDERR_FILENO) == 1), quiet_(quiet), json_(json) {}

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
  if (json_) {
    // Numbers only (a non-finite ETA is null): one object per line on stderr.
    auto num = [](double v) {
      char b[32];
      if (!std::isfinite(v)) return std::string("null");
      std::snprintf(b, sizeof b, "%.17g", v);
      return std::string(b);
    };
    std::fprintf(stderr,
                 "{\"progress\": %s, \"step\": %lld, \"time\": %s, \"wall_seconds\": %s, \"eta_seconds\": %s, "
                 "\"final\": %s%s}\n",
                 num(p.fraction).c_str(), static_cast<long long>(p.step), num(p.time).c_str(),
                 num(p.wall_seconds).c_str(), num(p.eta_seconds).c_str(), p.final ? "true" : "false",
                 p.live_name.empty() ? "" : (", \"" + p.live_name + "\": " + num(p.live_value)).c_str());
    std::fflush(stderr);
    return;
  }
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
