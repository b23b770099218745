// Resident memory of this process, for the benchmarks' bytes per particle.
#pragma once

#include <cstdint>

namespace gouge {

// Resident set size now (Linux /proc/self/statm), bytes; 0 if unavailable.
std::int64_t resident_bytes();
// Peak resident set size so far (getrusage), bytes.
std::int64_t peak_resident_bytes();

}  // namespace gouge
