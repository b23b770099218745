// Progress display: a live bar on a terminal, a periodic plain line
// otherwise, or (--json-progress, for scripts) one JSON object per line.
#pragma once

#include "gouge/run_loop.hpp"

namespace gouge::cli {

class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool quiet, bool json = false);
  void operator()(const Progress& p);
  double interval() const { return tty_ && !json_ ? 0.25 : 10.0; }

 private:
  bool tty_;
  bool quiet_;
  bool json_;
};

std::string format_duration(double seconds);

}  // namespace gouge::cli
