// Progress display: a live bar on a terminal, a periodic plain line otherwise.
#pragma once

#include "gouge/run_loop.hpp"

namespace gouge::cli {

class ProgressDisplay {
 public:
  explicit ProgressDisplay(bool quiet);
  void operator()(const Progress& p);
  double interval() const { return tty_ ? 0.25 : 10.0; }

 private:
  bool tty_;
  bool quiet_;
};

std::string format_duration(double seconds);

}  // namespace gouge::cli
