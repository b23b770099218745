// The per-particle force reduction in a fixed order (thread-count
// independent), and the flat walls' forces.
#pragma once

#include <cstdint>
#include <vector>

#include "gouge/reduce.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// Each particle sums, in a fixed order, first the contacts where it is id1 (a
// contiguous run of rows: the collider keeps the table sorted by id1), then
// those where it is id2 (in row order): the same bits for any number of
// threads, and no branch per contact. Rebuilt when the contact list changes.
class ForceReduction {
 public:
  void refresh(const Scene& s) {
    if (generation_ == s.contacts_generation && first1_.size() == s.size() + 1) return;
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
    as2_.assign(static_cast<std::size_t>(first2_[n]), 0);
    std::vector<std::int32_t> fill(first2_.begin(), first2_.end() - 1);
    walls_.clear();
    for (std::size_t k = 0; k < m; ++k) {
      if (id2[k] >= 0)
        as2_[static_cast<std::size_t>(fill[static_cast<std::size_t>(id2[k])]++)] = static_cast<std::int32_t>(k);
      else
        walls_.push_back(static_cast<std::int32_t>(k));
    }
    generation_ = s.contacts_generation;
  }

  // Adds the contacts' forces and torques to the particles (and flat walls).
  void apply(Scene& s, const double* cfx, const double* cfy, const double* ct1, const double* ct2) const {
    double* fx = s.particles.col(s.p.fx).data();
    double* fy = s.particles.col(s.p.fy).data();
    double* tq = s.particles.col(s.p.torque).data();
    const std::size_t n = s.size();
    const std::int32_t* f1 = first1_.data();
    const std::int32_t* f2 = first2_.data();
    const std::int32_t* a1 = sorted_by_id1_ ? nullptr : as1_.data();
    const std::int32_t* a2 = as2_.data();
#pragma omp parallel for schedule(static) if (worth_threads(n + s.contacts.size()))
    for (std::size_t p = 0; p < n; ++p) {
      double sx = 0, sy = 0, st = 0;
      for (std::int32_t e = f1[p]; e < f1[p + 1]; ++e) {
        const std::int32_t k = a1 ? a1[e] : e;
        sx += cfx[k];
        sy += cfy[k];
        st += ct1[k];
      }
      for (std::int32_t e = f2[p]; e < f2[p + 1]; ++e) {
        const std::int32_t k = a2[e];
        sx -= cfx[k];
        sy -= cfy[k];
        st += ct2[k];
      }
      fx[p] += sx;
      fy[p] += sy;
      tq[p] += st;
    }
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    for (auto& W : s.flat_walls) W.force[0] = W.force[1] = 0.0;
    for (std::int32_t k : walls_) {
      FlatWall& W = s.flat_walls[static_cast<std::size_t>(-id2[k] - 1)];
      W.force[0] -= cfx[k];
      W.force[1] -= cfy[k];
    }
  }

 private:
  std::uint64_t generation_ = ~std::uint64_t{0};
  bool sorted_by_id1_ = true;
  std::vector<std::int32_t> first1_, first2_, as1_, as2_, walls_;
};

}  // namespace gouge::contact
