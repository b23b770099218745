// The per-particle force reduction in a fixed order (thread-count
// independent), and the flat walls' forces.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "gouge/balance.hpp"
#include "gouge/contact/blocks.hpp"
#include "gouge/error.hpp"
#include "gouge/lanes.hpp"
#include "gouge/reduce.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// From this many contact rows (16 MB of the law's force records, half the
// L3 of the AMD EPYC measured; about 2e5 disks) the force records come from
// DRAM, and the reduction prefetches its id2 part's. Below, the prefetches
// only cost (1e4 disks: the law 1.04x with them). (cundall_strack prefetched
// particle 2's columns too, until the particles' strips put them in cache.)
inline constexpr std::size_t kPrefetchFromRows = std::size_t{1} << 19;

// The row records of a one-thread step: a ring of this many rows (64 KB,
// in L1 and L2), each record read back by the reduction a few hundred rows
// after the law wrote it, before the ring comes round to it again, where a
// whole table's records went to L2 at 1e3 disks and to DRAM at 1e6 (77 MB
// each step). 2048 measured faster than 8192 at every size (the step 0.957
// at 1e3, 0.960 at 2e3, 0.990 at 1e4, 0.987 at 1e6), and 1024 no faster
// (docs/performance.md, thirteenth session). A power of two: a record's
// slot is its row masked.
inline constexpr std::size_t kRecordRingRows = std::size_t{1} << 11;

// Each particle sums, in a fixed order, first the contacts where it is id1 (a
// contiguous run of rows: the collider keeps the table sorted by id1), then
// those where it is id2 (in row order): the same bits for any number of
// threads, and no branch per contact. Rebuilt when the contact list changes.
class ForceReduction {
 public:
  // `split`: the law will call split_apply (it fills the id2-ordered
  // arrays), else apply. Each builds only what its form reads: the id2
  // index for apply, the positions and arrays for split_apply (at 1e6 disks
  // the other form's arrays were 10 and 67 B per disk).
  void refresh(const Scene& s, bool split = false) {
    if (generation_ == s.contacts_generation && split_ == split && first1_.size() == s.size() + 1) return;
    const std::size_t n = s.size(), m = s.contacts.size();
    const std::int32_t* id1 = s.contacts.col(s.c.id1).data();
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    first1_.assign(n + 1, 0);
    first2_.assign(n + 1, 0);
    for (std::size_t k = 0; k < m; ++k) {
      ++first1_[static_cast<std::size_t>(id1[k]) + 1];
      if (id2[k] >= 0) ++first2_[static_cast<std::size_t>(id2[k]) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) {
      first1_[i + 1] += first1_[i];
      first2_[i + 1] += first2_[i];
    }
    sorted_by_id1_ = true;
    for (std::size_t k = 1; k < m && sorted_by_id1_; ++k) sorted_by_id1_ = id1[k - 1] <= id1[k];
    as1_.clear();
    if (!sorted_by_id1_) {  // a table not sorted by id1 (not from verlet_collider): list the rows
      as1_.assign(m, 0);
      std::vector<std::int32_t> fill(first1_.begin(), first1_.end() - 1);
      for (std::size_t k = 0; k < m; ++k)
        as1_[static_cast<std::size_t>(fill[static_cast<std::size_t>(id1[k])]++)] = static_cast<std::int32_t>(k);
    }
    const std::size_t m2 = static_cast<std::size_t>(first2_[n]);
    // as2_[e]: the row of entry e of the id2 lists (apply). pos2_[k]: where
    // row k's force goes in the id2-ordered arrays (split_apply; a wall row:
    // the spare slot at the end, never read).
    if (split) {
      free_vector(as2_);
      pos2_.assign(m + (m % 16 ? 16 - m % 16 : 0), static_cast<std::int32_t>(m2));
      f2x_.assign(m2 + 1, 0.0);
      f2y_.assign(m2 + 1, 0.0);
      t2_.assign(m2 + 1, 0.0);
    } else {
      as2_.assign(m2 + kUnrolled, 0);  // kUnrolled spare entries: sum_rows_one reads them, masked
      free_vector(pos2_), free_vector(f2x_), free_vector(f2y_), free_vector(t2_);
    }
    std::vector<std::int32_t> fill(first2_.begin(), first2_.end() - 1);
    walls_.clear();
    for (std::size_t k = 0; k < m; ++k) {
      if (id2[k] >= 0) {
        const std::int32_t e = fill[static_cast<std::size_t>(id2[k])]++;
        if (split)
          pos2_[k] = e;
        else
          as2_[static_cast<std::size_t>(e)] = static_cast<std::int32_t>(k);
      } else {
        walls_.push_back(static_cast<std::int32_t>(k));
      }
    }
    build_ring(n, m, split);
    generation_ = s.contacts_generation;
    split_ = split;
  }

  // Where the law stores row k's record for apply_rows_after: at 4 * (k &
  // mask) of an array of `rows` records. A ring of ring_rows() rows when
  // one thread runs the step on a table of more rows than that
  // (apply_rows_after then reduces each particle block as soon as the law
  // has written its rows, and keeps the rows the ring would lose too soon
  // aside), else every row at its own place (mask all ones). Valid after
  // refresh(s, false); the same answer as apply_rows_after's for the same
  // scene and team.
  struct RecordLayout {
    std::size_t rows, mask;
  };
  RecordLayout record_layout(const Scene& s) const {
    if (interleaved(s)) return {ring_rows_, ring_rows_ - 1};
    return {s.contacts.size(), ~std::size_t{0}};
  }
  // The ring's rows from the next refresh on (tests: a small ring on a
  // small table); a power of two of at least two of the law's blocks, or 0:
  // no ring.
  static bool valid_ring_rows(std::size_t rows) {
    return rows == 0 || (rows >= 2 * kContactBlock && (rows & (rows - 1)) == 0);
  }
  void set_ring_rows(std::size_t rows) {
    if (!valid_ring_rows(rows))
      throw Error("ForceReduction::set_ring_rows: " + std::to_string(rows) + " rows: 0 or a power of two of at least " +
                  std::to_string(2 * kContactBlock) + " is needed");
    ring_rows_ = rows;
    generation_ = ~std::uint64_t{0};
  }
  std::size_t ring_rows() const { return ring_rows_; }
  // The rows the interleaved form keeps aside: the far blocks' and the flat
  // walls' (tests).
  std::size_t rows_kept_aside() const { return aside_rows_.size(); }

  // For a law that stores each contact's force twice (split_apply): row k's
  // force on particle 1 at row k of its own columns, and again, with the
  // torque on particle 2, at pos2()[k] of id2_force_x/y and id2_torque, so
  // that the reduction reads both parts in order instead of gathering the
  // second through an index (on the Intel machine, at 1e4 disks and up,
  // those gathers missed the cache and were a third of the step; on the AMD
  // one the gathers were faster: cundall_strack's split_reduction_rows).
  // Valid after refresh(s, true);
  // wall rows point at a spare slot.
  const std::int32_t* pos2() const { return pos2_.data(); }
  double* id2_force_x() { return f2x_.data(); }
  double* id2_force_y() { return f2y_.data(); }
  double* id2_torque() { return t2_.data(); }

  // apply_rows() for a law that also filled the id2 arrays: the id1 part
  // from the row records, the id2 part from those arrays in order. The same
  // sums in the same order, so the same bits.
  void split_apply_rows(Scene& s, const double* rows) const {
    if (!split_) throw Error("ForceReduction::split_apply_rows after refresh(s, false): call refresh(s, true)");
    if (!rows) return walls_sum(s, nullptr, nullptr, 0);  // no contacts (an empty array's data()): nothing to add
    if (sorted_by_id1_)
      sum_streams(s, rows);
    else
      sum(s, rows, rows + 1, rows + 2, 4, f2x_.data(), f2y_.data(), t2_.data(), nullptr);
  }

  // apply() for a law that stores row k's force on particle 1 and the two
  // torques as one record, rows[4k .. 4k + 3] = (fx, fy, t1, t2): a row's
  // numbers are one load from one cache line, where the id2 part's gathers
  // from three columns took three (the law 0.887x at 1e4 disks with it,
  // docs/performance.md). The same sums in the same order as apply, so the
  // same bits.
  void apply_rows(Scene& s, const double* rows) const {
    if (split_) throw Error("ForceReduction::apply_rows after refresh(s, true): call refresh(s, false)");
    // No contacts (an empty array's data(), or no row 0 for sum_rows_one's
    // masked reads): nothing to add.
    if (!rows || s.contacts.size() == 0) return walls_sum(s, nullptr, nullptr, 0);
    const Sums t = sums(s);
    with_assign(s, [&](auto assign) {
      for_particle_blocks(s.particle_split, t.n, worth_threads(t.n + s.contacts.size()), [&](std::size_t lo, std::size_t hi) {
        sum_rows_range<decltype(assign)::value>(s, t, rows, lo, hi);
      });
    });
    walls_sum(s, rows, rows + 1, 4);
  }

  // before(b) for the law's `blocks` blocks of rows on `split`'s ranges, then
  // apply_rows on the records they wrote, in one run() of the thread team
  // (BalancedSplit::for_blocks_then: a barrier between them instead of a
  // second fork and join). The same sums in the same order, so the same bits.
  // `blocks` are the law's blocks of kContactBlock rows, and `rows` holds
  // the records as record_layout() says. With one thread on a table larger
  // than the ring the two interleave: after each of the law's blocks, the
  // particle blocks whose rows are now all written (a particle's partners
  // sit a few hundred rows from it in the collider's strips), so the
  // records are read from L1 or L2, not DRAM, and at 1e6 disks take a ring
  // of kRecordRingRows instead of 77 MB.
  template <class Before>
  void apply_rows_after(Scene& s, const double* rows, BalancedSplit& split, std::size_t blocks, Before&& before) const {
    if (split_) throw Error("ForceReduction::apply_rows_after after refresh(s, true): call refresh(s, false)");
    if (!rows || s.contacts.size() == 0) {  // no contacts: the law's (empty) blocks, and nothing to add (the reset stays pending)
      split.for_blocks(blocks, false, before);
      return walls_sum(s, nullptr, nullptr, 0);
    }
    if (interleaved(s)) return interleave(s, rows, blocks, before);
    const Sums t = sums(s);
    const std::size_t particle_blocks = (t.n + kParticleBlock - 1) / kParticleBlock;
    const bool worth = worth_threads(t.n + s.contacts.size());
    with_assign(s, [&](auto assign) {
      BalancedSplit::for_blocks_then(split, blocks, before, s.particle_split, particle_blocks,
                                     [&](std::size_t b) {
                                       sum_rows_range<decltype(assign)::value>(
                                           s, t, rows, b * kParticleBlock, std::min(t.n, (b + 1) * kParticleBlock));
                                     },
                                     worth);
    });
    walls_sum(s, rows, rows + 1, 4);
  }

  // Adds the contacts' forces and torques to the particles (and flat walls).
  void apply(Scene& s, const double* cfx, const double* cfy, const double* ct1, const double* ct2) const {
    if (split_) throw Error("ForceReduction::apply after refresh(s, true): call refresh(s, false)");
    sum(s, cfx, cfy, ct1, 1, cfx, cfy, ct2, as2_.data());
  }

 private:
  // The id1 part from rows k of (cfx, cfy, ct1), entry stride1 k of each
  // (4: the row records); the id2 part from rows a2[e] of (gx, gy, gt), or,
  // with a2 null, from entries e themselves.
  void sum(Scene& s, const double* cfx, const double* cfy, const double* ct1, std::size_t stride1, const double* gx,
           const double* gy, const double* gt, const std::int32_t* a2) const {
    const Sums t = sums(s);
    with_assign(s, [&](auto assign) {
      for_particle_blocks(s.particle_split, t.n, worth_threads(t.n + s.contacts.size()), [&](std::size_t lo, std::size_t hi) {
        for (std::size_t p = lo; p < hi; ++p)
          sum_one<assign>(p, t.f1, t.f2, t.a1, a2, cfx, cfy, ct1, stride1, gx, gy, gt, t.fx, t.fy, t.tq);
      });
    });
    walls_sum(s, cfx, cfy, stride1);
  }

  // body(assign) with assign a std::bool_constant: true where the scene's
  // force reset is pending (Scene::force_reset_pending; a law that starts
  // the sums, Engine::starts_force_sums), and the reset then done. Each
  // particle's sum is then put in its force instead of added to it: the same
  // bits, since 0 + x is x for every sum x here (a sum that starts at +0.0 is
  // never -0.0).
  template <class Body>
  static void with_assign(Scene& s, Body&& body) {
    if (s.force_reset_pending) {
      body(std::true_type{});
      s.force_reset_pending = false;
    } else {
      body(std::false_type{});
    }
  }
  template <bool Assign>
  static void put(double& f, double sum) {
    if constexpr (Assign)
      f = sum;
    else
      f += sum;
  }

  // body(lo, hi) for blocks [lo, hi) of the `count` particles (or lane
  // groups) in parallel, the threads' ranges following their speeds
  // (balance.hpp): each particle's sum is its own, so the same bits on any
  // split. Blocks of particles take the scene's partition (the integrator
  // reads these rows next), lane groups the reduction's own.
  template <class Body>
  static void for_particle_blocks(BalancedSplit& split, std::size_t count, bool worth, Body&& body) {
    const std::size_t blocks = (count + kParticleBlock - 1) / kParticleBlock;
    split.for_blocks(blocks, worth, [&](std::size_t b) {
      body(b * kParticleBlock, std::min(count, (b + 1) * kParticleBlock));
    });
  }
  // apply_rows's prefetches: kAhead entries ahead (about 210 particles, 16
  // KB of records: what the DRAM's latency needs at this loop's speed).
  static constexpr std::int32_t kAhead = 512, kPrefetchPerParticle = 2;
  // sum_rows_one's entries per part taken without a branch (four-lane
  // build): a particle's runs are 2.4 entries long on average in a dense
  // layer, 0 to 7 (each length 0 to 4 about equally likely, 14 % longer),
  // and a loop over them missed its exit once per part and particle. Five
  // measured slower than four (1.08 at 1e4 disks). The id2 index holds
  // kUnrolled spare entries at its end, which those reads may reach.
  static constexpr std::int32_t kUnrolled = 4;

  // What every form's loop over particles adds to and reads.
  struct Sums {
    double *fx, *fy, *tq;           // the particles' forces and torques
    std::size_t n;                  // particles
    const std::int32_t *f1, *f2;    // each particle's first entry as particle 1, as particle 2
    const std::int32_t* a1;         // the id1 entries' rows, or null: the entries are the rows
  };
  Sums sums(Scene& s) const {
    return {s.particles.col(s.p.fx).data(), s.particles.col(s.p.fy).data(), s.particles.col(s.p.torque).data(),
            s.size(),                       first1_.data(),                 first2_.data(),
            sorted_by_id1_ ? nullptr : as1_.data()};
  }

  // apply_rows's sums for particles [lo, hi).
  // Ring: the records in a ring of mask + 1 rows (record_layout).
  template <bool Assign, bool Ring = false>
  void sum_rows_range(const Scene& s, const Sums& t, const double* rows, std::size_t lo, std::size_t hi,
                      std::size_t mask = ~std::size_t{0}) const {
    const std::int32_t* a2 = as2_.data();
    // The id2 part's rows belong to other particles' runs (half of them
    // later ones: pairs are oriented by uid, not by row). In a large table
    // (at 1e6 disks, 77 MB of records) those not yet read come from DRAM,
    // and the gathered load was two thirds of this loop's samples (Morton
    // order; 1.022x slower without the prefetch with the strips): ask for
    // the rows of the entries kAhead on now, a fixed number per particle (no
    // loop to mispredict; the mean is 2.4 entries per particle, a line holds
    // two records, and three per particle measured no faster: 1.03 at 1e6,
    // 4 rounds). Only in a large table (kPrefetchFromRows).
    const bool far = !Ring && s.contacts.size() >= kPrefetchFromRows;
    const std::int32_t last2 = t.f2[t.n] - 1;  // the id2 lists' last entry (-1: none)
    if (far && last2 >= 0) {
      for (std::size_t p = lo; p < hi; ++p) {
        const std::int32_t e = t.f2[p] + kAhead;
        for (std::int32_t j = 0; j < kPrefetchPerParticle; ++j)
          __builtin_prefetch(rows + 4 * static_cast<std::size_t>(a2[std::min(e + j, last2)]));
        sum_rows_one<Assign>(p, t.f1, t.f2, t.a1, a2, rows, t.fx, t.fy, t.tq);
      }
    } else {
      for (std::size_t p = lo; p < hi; ++p)
        sum_rows_one<Assign, Ring>(p, t.f1, t.f2, t.a1, a2, rows, t.fx, t.fy, t.tq, mask);
    }
  }

  // Particle p's sum, one entry at a time: its run as particle 1 (rows
  // a1[e], or e with a1 null), then its list as particle 2 (entries a2[e] of
  // gx/gy/gt, or e).
  template <bool Assign>
  static void sum_one(std::size_t p, const std::int32_t* f1, const std::int32_t* f2, const std::int32_t* a1,
                      const std::int32_t* a2, const double* cfx, const double* cfy, const double* ct1,
                      std::size_t stride1, const double* gx, const double* gy, const double* gt, double* fx,
                      double* fy, double* tq) {
    double sx = 0, sy = 0, st = 0;
    for (std::int32_t e = f1[p]; e < f1[p + 1]; ++e) {
      const std::size_t k = stride1 * static_cast<std::size_t>(a1 ? a1[e] : e);
      sx += cfx[k];
      sy += cfy[k];
      st += ct1[k];
    }
    for (std::int32_t e = f2[p]; e < f2[p + 1]; ++e) {
      const std::int32_t k = a2 ? a2[e] : e;
      sx -= gx[k];
      sy -= gy[k];
      st += gt[k];
    }
    put<Assign>(fx[p], sx);
    put<Assign>(fy[p], sy);
    put<Assign>(tq[p], st);
  }

  // sum_one from row records: (sx, sy, st) as three lanes of one register,
  // each lane the scalar sum's operations (x - y is x + (-y) in IEEE
  // arithmetic, so the id2 part adds the record with fx and fy negated and
  // t2 moved to the torque's lane).
  template <bool Assign, bool Ring = false>
  static void sum_rows_one(std::size_t p, const std::int32_t* f1, const std::int32_t* f2, const std::int32_t* a1,
                           const std::int32_t* a2, const double* rows, double* fx, double* fy, double* tq,
                           std::size_t ring_mask = ~std::size_t{0}) {
    // Row k's record: at 4k, or 4 (k & ring_mask) in a ring (record_layout).
    auto row = [rows, ring_mask](std::int32_t k) {
      const std::size_t r = static_cast<std::size_t>(k);
      return rows + 4 * (Ring ? r & ring_mask : r);
    };
#if defined(__AVX2__)
    __m256d acc = _mm256_setzero_pd();  // sx, sy, st, (t2 of the id1 rows: unused)
    const __m256d flip = _mm256_set_pd(0.0, 0.0, -0.0, -0.0);
    const std::int32_t b1 = f1[p], n1 = f1[p + 1] - b1, b2 = f2[p], n2 = f2[p + 1] - b2;
    // The first kUnrolled entries of each part without a branch: entry j, or
    // past the part's end row 0 read and masked to +0.0, which leaves every
    // lane's sum as it is (the sums start at +0.0, so they are never -0.0;
    // the id2 part's flipped zero is -0.0, the identity of addition). Then
    // the rest of a longer part in a loop: the same additions in the same
    // order as one loop per part, the same bits. (ForceReduction tests fail
    // if a masked entry is added.) At 1e4 disks the step 0.956x.
    auto masked = [&](std::int32_t k, std::int32_t j, std::int32_t n) {
      const std::int32_t keep = -static_cast<std::int32_t>(j < n);
      const __m256d mask = _mm256_castsi256_pd(_mm256_set1_epi64x(static_cast<std::int64_t>(keep)));
      return _mm256_and_pd(_mm256_loadu_pd(row(k & keep)), mask);
    };
    if (!a1) {
      for (std::int32_t j = 0; j < kUnrolled; ++j) acc = _mm256_add_pd(acc, masked(b1 + j, j, n1));
      for (std::int32_t e = b1 + kUnrolled; e < b1 + n1; ++e) acc = _mm256_add_pd(acc, _mm256_loadu_pd(row(e)));
    } else {
      for (std::int32_t e = b1; e < b1 + n1; ++e) acc = _mm256_add_pd(acc, _mm256_loadu_pd(row(a1[e])));
    }
    for (std::int32_t j = 0; j < kUnrolled; ++j)
      acc = _mm256_add_pd(acc, _mm256_xor_pd(_mm256_permute_pd(masked(a2[b2 + j], j, n2), 0b0110), flip));
    const std::int32_t e2 = b2 + n2;
    for (std::int32_t e = b2 + kUnrolled; e < e2; ++e) {
      const __m256d r = _mm256_permute_pd(_mm256_loadu_pd(row(a2[e])), 0b0110);  // fx fy t2 t1
      acc = _mm256_add_pd(acc, _mm256_xor_pd(r, flip));
    }
    alignas(32) double out[4];
    _mm256_store_pd(out, acc);
    put<Assign>(fx[p], out[0]);
    put<Assign>(fy[p], out[1]);
    put<Assign>(tq[p], out[2]);
#else
    double sx = 0, sy = 0, st = 0;
    for (std::int32_t e = f1[p]; e < f1[p + 1]; ++e) {
      const double* r = row(a1 ? a1[e] : e);
      sx += r[0], sy += r[1], st += r[2];
    }
    for (std::int32_t e = f2[p]; e < f2[p + 1]; ++e) {
      const double* r = row(a2[e]);
      sx -= r[0], sy -= r[1], st += r[3];
    }
    put<Assign>(fx[p], sx);
    put<Assign>(fy[p], sy);
    put<Assign>(tq[p], st);
#endif
  }

  // split_apply_rows on a table sorted by id1: both parts of every particle's
  // sum are runs of consecutive entries, summed for lanes::W particles at a
  // time. Lane l adds its particle's run entry by entry, in order, as sum()
  // does; a lane whose run is shorter than the longest of the group adds
  // +0.0 (a sum that starts at +0.0 never is -0.0, so x + 0.0 is x: the
  // same bits). One loop exit to mispredict per group and part, instead of
  // two per particle (the branchy loops cost a third of the step at 1e4).
  void sum_streams(Scene& s, const double* rows) const {
    using W = lanes::W;
    using V = W::V;
    constexpr int w = W::width;
    double* fx = s.particles.col(s.p.fx).data();
    double* fy = s.particles.col(s.p.fy).data();
    double* tq = s.particles.col(s.p.torque).data();
    const std::size_t n = s.size(), groups = n / w;
    const std::int32_t* f1 = first1_.data();
    const std::int32_t* f2 = first2_.data();
    const double *gx = f2x_.data(), *gy = f2y_.data(), *gt = t2_.data();
    with_assign(s, [&](auto assign) {
      for_particle_blocks(balance_, groups, worth_threads(n + s.contacts.size()), [&](std::size_t g_lo, std::size_t g_hi) {
        for (std::size_t g = g_lo; g < g_hi; ++g) {
          const std::size_t p = g * w;
          V sx = W::set(0.0), sy = W::set(0.0), st = W::set(0.0);
          // Entry e of a part at stride * e of a, b, c (4: the row records).
          auto part = [&](const std::int32_t* first, const double* a, const double* b, const double* c, std::int32_t stride,
                          bool minus) {
            std::int32_t idx[w], most = 0;
            double len[w];
            for (int l = 0; l < w; ++l) {
              idx[l] = stride * first[p + l];
              len[l] = first[p + l + 1] - first[p + l];
              most = std::max(most, first[p + l + 1] - first[p + l]);
            }
            const V count = W::load(len);
            for (std::int32_t j = 0; j < most; ++j) {
              const typename W::M m = W::lt(W::set(static_cast<double>(j)), count);
              const V va = W::gather_m(a, idx, m), vb = W::gather_m(b, idx, m), vc = W::gather_m(c, idx, m);
              if (minus) {
                sx = sx - va;
                sy = sy - vb;
              } else {
                sx = sx + va;
                sy = sy + vb;
              }
              st = st + vc;
              for (int l = 0; l < w; ++l) idx[l] += stride;
            }
          };
          part(f1, rows, rows + 1, rows + 2, 4, false);
          part(f2, gx, gy, gt, 1, true);
          if constexpr (assign) {
            W::store(fx + p, sx);
            W::store(fy + p, sy);
            W::store(tq + p, st);
          } else {
            W::store(fx + p, W::load(fx + p) + sx);
            W::store(fy + p, W::load(fy + p) + sy);
            W::store(tq + p, W::load(tq + p) + st);
          }
        }
      });
      for (std::size_t p = groups * w; p < n; ++p)
        sum_one<assign>(p, f1, f2, nullptr, nullptr, rows, rows + 1, rows + 2, 4, gx, gy, gt, fx, fy, tq);
    });
    walls_sum(s, rows, rows + 1, 4);
  }

  // Whether apply_rows_after interleaves (one thread runs the step).
  // Only for a table larger than the ring: below, the records stay in
  // cache anyway, and the interleaving measured slower (at 1e3 disks, the
  // step 1.02x).
  bool interleaved(const Scene& s) const {
    return ring_ && (!worth_threads(s.size() + s.contacts.size()) || team().width() <= 1);
  }

  // The ring's tables (refresh): each particle block's first and last row
  // (the rows of its particles' runs and id2 lists), the blocks the ring can
  // serve in the order of their last rows, and the rest ("far": a block
  // whose rows span more than the ring holds when it becomes ready, such as
  // the particles at the periodic seam, whose partners are at the table's
  // other end), whose rows, with the flat walls' rows, are copied aside as
  // the law writes them and read from there.
  void build_ring(std::size_t n, std::size_t m, bool split) {
    const std::size_t pb = (n + kParticleBlock - 1) / kParticleBlock;
    free_vector(ready_order_), free_vector(ready_row_), free_vector(far_blocks_), free_vector(aside_rows_);
    ring_ = !split && sorted_by_id1_ && ring_rows_ > 0 && m > ring_rows_;
    if (ring_) {
      std::vector<std::int64_t> last(pb);
      for (std::size_t b = 0; b < pb; ++b) {
        const std::size_t lo = b * kParticleBlock, hi = std::min(n, lo + kParticleBlock);
        std::int64_t r0 = std::numeric_limits<std::int64_t>::max(), r1 = -1;
        if (first1_[hi] > first1_[lo]) r0 = first1_[lo], r1 = first1_[hi] - 1;
        for (std::int32_t e = first2_[lo]; e < first2_[hi]; ++e) {
          const std::int64_t k = as2_[static_cast<std::size_t>(e)];
          r0 = std::min(r0, k), r1 = std::max(r1, k);
        }
        last[b] = r1;
        // Ready after the law's block holding its last row; the ring then
        // holds the ring_rows_ rows before that block's end.
        const std::int64_t written =
            (r1 / static_cast<std::int64_t>(kContactBlock) + 1) * static_cast<std::int64_t>(kContactBlock);
        if (r1 >= 0 && r0 < written - static_cast<std::int64_t>(ring_rows_))
          far_blocks_.push_back(static_cast<std::int32_t>(b));
        else
          ready_order_.push_back(static_cast<std::int32_t>(b));
      }
      std::stable_sort(ready_order_.begin(), ready_order_.end(), [&](std::int32_t a, std::int32_t b) {
        return last[static_cast<std::size_t>(a)] < last[static_cast<std::size_t>(b)];
      });
      ready_row_.resize(ready_order_.size());
      for (std::size_t j = 0; j < ready_order_.size(); ++j)
        ready_row_[j] = last[static_cast<std::size_t>(ready_order_[j])];
      for (std::int32_t b : far_blocks_) {
        const std::size_t lo = static_cast<std::size_t>(b) * kParticleBlock, hi = std::min(n, lo + kParticleBlock);
        for (std::int32_t k = first1_[lo]; k < first1_[hi]; ++k) aside_rows_.push_back(k);
        for (std::int32_t e = first2_[lo]; e < first2_[hi]; ++e)
          aside_rows_.push_back(as2_[static_cast<std::size_t>(e)]);
      }
      aside_rows_.insert(aside_rows_.end(), walls_.begin(), walls_.end());
      std::sort(aside_rows_.begin(), aside_rows_.end());
      aside_rows_.erase(std::unique(aside_rows_.begin(), aside_rows_.end()), aside_rows_.end());
    }
    aside_.assign(4 * aside_rows_.size(), 0.0);
  }
  // Row k's slot among the rows kept aside (it is one).
  std::size_t aside_slot(std::int32_t k) const {
    return static_cast<std::size_t>(std::lower_bound(aside_rows_.begin(), aside_rows_.end(), k) - aside_rows_.begin());
  }

  // apply_rows_after on one thread: the law's blocks in order, each followed
  // by the particle blocks it made ready (their sums are each particle's
  // own, so the order of the blocks changes no bits), then the far blocks
  // from the rows kept aside.
  template <class Before>
  void interleave(Scene& s, const double* rows, std::size_t blocks, Before& before) const {
    const std::size_t m = s.contacts.size();
    if (blocks != (m + kContactBlock - 1) / kContactBlock)
      throw Error("ForceReduction::apply_rows_after: " + std::to_string(blocks) + " blocks for " + std::to_string(m) +
                  " rows; the law's blocks are kContactBlock rows");
    const Sums t = sums(s);
    const std::size_t mask = ring_rows_ - 1;
    with_assign(s, [&](auto assign) {
      constexpr bool A = decltype(assign)::value;
      std::size_t j = 0, a = 0;
      auto reduce_ready = [&](std::int64_t written) {
        for (; j < ready_order_.size() && ready_row_[j] < written; ++j) {
          const std::size_t b = static_cast<std::size_t>(ready_order_[j]);
          sum_rows_range<A, true>(s, t, rows, b * kParticleBlock, std::min(t.n, (b + 1) * kParticleBlock), mask);
        }
      };
      for (std::size_t b = 0; b < blocks; ++b) {
        before(b);
        const std::int64_t written = static_cast<std::int64_t>(std::min(m, (b + 1) * kContactBlock));
        for (; a < aside_rows_.size() && aside_rows_[a] < written; ++a) {
          const double* r = rows + 4 * (static_cast<std::size_t>(aside_rows_[a]) & mask);
          std::copy(r, r + 4, aside_.data() + 4 * a);
        }
        reduce_ready(written);
      }
      reduce_ready(std::numeric_limits<std::int64_t>::max());
      for (std::int32_t fb : far_blocks_) {
        const std::size_t lo = static_cast<std::size_t>(fb) * kParticleBlock, hi = std::min(t.n, lo + kParticleBlock);
        for (std::size_t p = lo; p < hi; ++p) sum_aside<A>(p, t);
      }
    });
    walls_sum_aside(s);
  }

  // Particle p's sum (a far block's) from the rows kept aside: sum_one's
  // additions in its order, so the same bits as every other form.
  template <bool Assign>
  void sum_aside(std::size_t p, const Sums& t) const {
    double sx = 0, sy = 0, st = 0;
    for (std::int32_t k = t.f1[p]; k < t.f1[p + 1]; ++k) {
      const double* r = aside_.data() + 4 * aside_slot(k);
      sx += r[0], sy += r[1], st += r[2];
    }
    for (std::int32_t e = t.f2[p]; e < t.f2[p + 1]; ++e) {
      const double* r = aside_.data() + 4 * aside_slot(as2_[static_cast<std::size_t>(e)]);
      sx -= r[0], sy -= r[1], st += r[3];
    }
    put<Assign>(t.fx[p], sx);
    put<Assign>(t.fy[p], sy);
    put<Assign>(t.tq[p], st);
  }
  void walls_sum_aside(Scene& s) const {
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    for (auto& W : s.flat_walls) W.force[0] = W.force[1] = 0.0;
    for (std::int32_t k : walls_) {
      FlatWall& W = s.flat_walls[static_cast<std::size_t>(-id2[k] - 1)];
      const double* r = aside_.data() + 4 * aside_slot(k);
      W.force[0] -= r[0];
      W.force[1] -= r[1];
    }
  }

  // Row k's force at stride * k of cfx and cfy.
  void walls_sum(Scene& s, const double* cfx, const double* cfy, std::size_t stride) const {
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    for (auto& W : s.flat_walls) W.force[0] = W.force[1] = 0.0;
    for (std::int32_t k : walls_) {
      FlatWall& W = s.flat_walls[static_cast<std::size_t>(-id2[k] - 1)];
      W.force[0] -= cfx[stride * static_cast<std::size_t>(k)];
      W.force[1] -= cfy[stride * static_cast<std::size_t>(k)];
    }
  }

  std::uint64_t generation_ = ~std::uint64_t{0};
  bool sorted_by_id1_ = true;
  bool split_ = false;
  std::vector<std::int32_t> first1_, first2_, as1_, as2_, walls_, pos2_;
  std::vector<double> f2x_, f2y_, t2_;  // split_apply's id2-ordered forces and torques
  // The interleaved form's tables (build_ring).
  std::size_t ring_rows_ = kRecordRingRows;
  bool ring_ = false;                      // the table has more rows than the ring
  std::vector<std::int32_t> ready_order_;  // the particle blocks the ring serves, by their last row
  std::vector<std::int64_t> ready_row_;    // ... and that row
  std::vector<std::int32_t> far_blocks_;   // the others, reduced last from aside_
  std::vector<std::int32_t> aside_rows_;   // the rows kept aside (the far blocks', the flat walls'), sorted
  mutable std::vector<double> aside_;      // their records, four doubles each
  mutable BalancedSplit balance_;       // the threads' ranges of lane groups (sum_streams)
};

}  // namespace gouge::contact
