// The batched form of the contact loop, which cundall_strack runs: contacts
// go through the law in batches of kBatch rows, lanes::W rows at a time (the
// build's SIMD width, gouge/lanes.hpp), as two straight, branch-free loops
// of arithmetic and selects (the geometry, then the law; cundall_strack.cpp).
// There is no "touching or not" branch to mispredict: in a sheared layer
// about 40 % of the Verlet-list pairs do not touch, in no pattern.
//
// A pair that does not touch goes through the same arithmetic and has its
// results selected away (its stiffness and shear force are 0, so nothing it
// computes can reach a particle); a quotient it forms may be inf or NaN,
// which is never stored. That costs the non-touching pairs a square root
// and a division each. The same template run one row at a time
// (cundall_strack.one_at_a_time) gives the same bits 2.5x slower at 1e3
// disks (docs/performance.md).
//
// Disk-disk pairs read the particle columns directly. A scene with flat
// walls first gathers each batch into a PairBatch (gather()), where a wall
// pair looks like a disk pair to the arithmetic.
//
// gouge/contact/ has the scalar helpers that rate_state uses;
// reference_law.hpp writes the Cundall-Strack law with them, one contact at
// a time, and tests/test_law_reference.cpp checks that this batched form
// gives its bits.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gouge/contact.hpp"

namespace gouge::contact {

// Rows per batch: a batch's arrays (24 of them, 24 KB) stay in the L1 cache.
inline constexpr std::size_t kBatch = 128;
static_assert(kContactBlock % kBatch == 0, "a block is a whole number of batches");

// What one batch of pairs needs from the particles, gathered (row i is
// contact k0 + i), and the batch's per-pair energies. A flat-wall pair has
// wall = 1, its distance h from the wall, the wall's inward normal in
// (wnx, wny), r2 = 0, and dx = 1, dy = 0 (harmless values: its disk-disk
// arithmetic is selected away).
struct PairBatch {
  double dx[kBatch], dy[kBatch];    // from 1 to 2, with the periodic image
  double R[kBatch], r1[kBatch], r2[kBatch];
  double dvx[kBatch], dvy[kBatch];  // v2 - v1 (a wall: its velocity - v1)
  double rw[kBatch];                // r1 ω1 + r2 ω2
  double wall[kBatch], h[kBatch], wnx[kBatch], wny[kBatch];
  double mred[kBatch];              // reduced mass (only with viscous damping)
  // The geometry stage's results for the law stage (cundall_strack.cpp).
  double g_nx[kBatch], g_ny[kBatch], g_delta[kBatch], g_vrx[kBatch], g_vry[kBatch], g_vn_plain[kBatch];
  double g_arm1[kBatch], g_arm2[kBatch], g_kn_new[kBatch], g_touch[kBatch], g_was_real[kBatch];
  // This batch's energies as lane_sum's eight partial sums (row i adds to
  // lane i % 8, in row order; gouge/reduce.hpp), kept by the law itself so
  // that a row stores no energy and the batch sums none back: a row adds
  // only where its energy can be nonzero (a contact that forms, slides, or
  // is damped). Adding a zero is what it skips, and a sum that starts at
  // +0.0 never is -0.0, so s + 0.0 is s: the same bits as summing every row.
  double s_friction[kSumLanes], s_viscous[kSumLanes], s_onset[kSumLanes];
  void clear_energies() {
    for (std::size_t l = 0; l < kSumLanes; ++l) s_friction[l] = s_viscous[l] = s_onset[l] = 0.0;
  }
};

// Adds L::width rows' energies v (rows i, i + 1, ...) to their lanes of the
// partial sums s (L::width divides kSumLanes and i is a multiple of it).
template <class L>
inline void add_to_lanes(double* s, std::size_t i, typename L::V v) {
  static_assert(kSumLanes % L::width == 0, "a group of rows falls in one lane_sum group");
  double* lane = s + i % kSumLanes;
  L::store(lane, L::load(lane) + v);
}

inline void gather(const ParticleView& P, const ColumnPointers& c, std::size_t k0, std::size_t n, bool need_mass,
                   PairBatch& b) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = k0 + i;
    const std::int32_t p = c.id1[k], q = c.id2[k];
    b.r1[i] = P.r[p];
    if (q >= 0) {
      b.dx[i] = P.x[q] + c.shx[k] * P.Lx - P.x[p];
      b.dy[i] = P.y[q] + c.shy[k] * P.Ly - P.y[p];
      b.r2[i] = P.r[q];
      b.R[i] = P.r[p] + P.r[q];
      b.dvx[i] = P.vx[q] - P.vx[p];
      b.dvy[i] = P.vy[q] - P.vy[p];
      b.rw[i] = P.r[p] * P.w[p] + P.r[q] * P.w[q];
      b.wall[i] = 0.0;
      b.h[i] = b.wnx[i] = b.wny[i] = 0.0;
    } else {
      const FlatWall& W = P.walls[-q - 1];
      b.dx[i] = 1.0;
      b.dy[i] = 0.0;
      b.r2[i] = 0.0;
      b.R[i] = P.r[p];
      b.dvx[i] = W.velocity[0] - P.vx[p];
      b.dvy[i] = W.velocity[1] - P.vy[p];
      b.rw[i] = P.r[p] * P.w[p];
      b.wall[i] = 1.0;
      b.h[i] = (P.x[p] - W.point[0]) * W.normal[0] + (P.y[p] - W.point[1]) * W.normal[1];
      b.wnx[i] = -W.normal[0];  // from the particle (1) towards the wall (2)
      b.wny[i] = -W.normal[1];
    }
    if (need_mass) b.mred[i] = reduced_mass(P, p, q);
  }
}

// Calls body(k0, count) for consecutive batches of at most kBatch rows
// covering rows [lo, hi) (one block of contact::EnergyBlocks), in order, so
// that the block's energy sums have the same bits for any number of threads.
template <class Body>
void for_each_batch_of(std::size_t lo, std::size_t hi, Body&& body) {
  for (std::size_t k0 = lo; k0 < hi; k0 += kBatch) body(k0, std::min(kBatch, hi - k0));
}

}  // namespace gouge::contact
