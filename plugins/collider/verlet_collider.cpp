#include "verlet_collider.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "gouge/checkpoint.hpp"
#include "gouge/error.hpp"
#include "gouge/reduce.hpp"
#include "gouge/thread_team.hpp"
#include "gouge/units.hpp"

namespace gouge::collider {

const ParamList& VerletCollider::params() {
  static const ParamList p = {
      Param::real("skin", "m", "Verlet distance added to the contact distance; absent: skin_factor x smallest radius")
          .opt()
          .above(0),
      Param::real("skin_factor", "", "skin as a fraction of the smallest radius (YADE verletDist = -0.5)").def("0.5").above(0),
      Param::integer("sort_every",
                     "re-sort the particle rows in space every this many rebuilds (0: never; the rows then stay in "
                     "the order the scene built them, as YADE's bodies do)")
          .def("10")
          .at_least(0),
  };
  return p;
}

VerletCollider::VerletCollider(const Params& p, Scene& s)
    : skin_(p.has("skin") ? p.real("skin") : 0.0), skin_factor_(p.real("skin_factor")), sort_every_(p.integer("sort_every")) {
  rebuilds_q_ = s.publish(p.label() + ".rebuilds", "", "number of pair-list rebuilds so far", p.label());
}

void VerletCollider::setup(Scene& s) {
  const auto& r = s.particles.col(s.p.radius);
  if (r.empty()) throw Error("the scene has no particles");
  if (skin_ == 0.0) skin_ = skin_factor_ * *std::min_element(r.begin(), r.end());
  // Checked at load, not at the first step: a disk must not touch its own image.
  const double h = 2.0 * *std::max_element(r.begin(), r.end()) + skin_;
  for (int ax = 0; ax < 2; ++ax)
    if (s.cell.periodic(ax) && s.cell.period[ax] <= h)
      throw Error(std::string("the periodic length along ") + (ax ? "y" : "x") + " (" + format_in(s.cell.period[ax], "m") +
                  ") must exceed the largest diameter plus the skin (" + format_in(h, "m") +
                  "), or a disk would touch its own image");
}

bool VerletCollider::needs_rebuild(const Scene& s) const {
  if (!built_ || ref_x_.size() != s.size() || ref_walls_.size() != 2 * s.flat_walls.size()) return true;
  const double* x = s.particles.col(s.p.x).data();
  const double* y = s.particles.col(s.p.y).data();
  const double lim2 = 0.25 * skin_ * skin_;
  const std::size_t n = s.size();
  // Any particle, walls included, that moved more than skin/2 may now touch
  // one it was not paired with.
  const double* rx = ref_x_.data();
  const double* ry = ref_y_.data();
  // Whether any moved that far, as an OR of 0/1 flags: the same answer for
  // any thread count, and a loop without a branch, which vectorizes (the
  // logical OR with its early exit did not: 3 % of a step at 1e3 disks).
  std::atomic<int> moved{0};
  parallel_ranges(n, worth_threads_light(n), [&](std::size_t lo, std::size_t hi) {
    int any = 0;
    for (std::size_t i = lo; i < hi; ++i) {
      const double dx = x[i] - rx[i], dy = y[i] - ry[i];
      any |= dx * dx + dy * dy > lim2;
    }
    if (any) moved.store(1, std::memory_order_relaxed);
  });
  if (moved.load(std::memory_order_relaxed)) return true;
  for (std::size_t w = 0; w < s.flat_walls.size(); ++w) {
    const double dx = s.flat_walls[w].point[0] - ref_walls_[2 * w], dy = s.flat_walls[w].point[1] - ref_walls_[2 * w + 1];
    if (dx * dx + dy * dy > lim2) return true;
  }
  return false;
}

void VerletCollider::step(Scene& s) {
  if (needs_rebuild(s)) rebuild(s);
}

// Re-sorts the particles in space, then the contact rows (renamed to the new
// rows) by key again, which the merge in rebuild() relies on.
void VerletCollider::sort_particles(Scene& s) {
  s.permute_particles(spatial_order(s, skin_));
  Table& C = s.contacts;
  const auto& c1 = C.col(s.c.id1);
  const auto& c2 = C.col(s.c.id2);
  const auto& csx = C.col(s.c.shift_x);
  const auto& csy = C.col(s.c.shift_y);
  // The search's working arrays, free until the search below.
  order_by_pair(C.size(), s.size(), [&](std::size_t k) { return Pair{c1[k], c2[k], csx[k], csy[k]}; }, scratch_.order,
                scratch_.start, scratch_.fill);
  C.permute(scratch_.order);
}

void VerletCollider::rebuild(Scene& s) {
  // The workspace (the contact law's force records) is dead between steps:
  // its memory goes back before the search's arrays are allocated, and those
  // go back at the end, so that the run's peak holds one or the other, not
  // both.
  s.workspace.release();
  if (sort_every_ > 0 && rebuilds_ % sort_every_ == 0) sort_particles(s);
  ++rebuilds_;
  search_pairs(s, skin_, scratch_);
  Table& C = s.contacts;
  const std::size_t old_n = C.size();
  const auto& o1 = C.col(s.c.id1);
  const auto& o2 = C.col(s.c.id2);
  const auto& osx = C.col(s.c.shift_x);
  const auto& osy = C.col(s.c.shift_y);
  // Both lists are sorted by key: merge to find where each new pair was.
  std::vector<std::int32_t>& from = from_;
  from.clear();
  from.reserve(scratch_.order.size());  // the pairs found, a few more than the new rows: no doubling
  std::size_t k = 0;
  for_each_found(scratch_, [&](const Pair& p) {
    while (k < old_n && Pair{o1[k], o2[k], osx[k], osy[k]} < p) ++k;
    from.push_back(k < old_n && Pair{o1[k], o2[k], osx[k], osy[k]} == p ? static_cast<std::int32_t>(k) : -1);
  });
  C.remap(from);  // carries every column, plugin history included, to the new rows
  auto& n1 = C.col(s.c.id1);
  auto& n2 = C.col(s.c.id2);
  auto& nsx = C.col(s.c.shift_x);
  auto& nsy = C.col(s.c.shift_y);
  std::size_t j = 0;
  for_each_found(scratch_, [&](const Pair& p) {
    n1[j] = p.id1;
    n2[j] = p.id2;
    nsx[j] = p.sx;
    nsy[j] = p.sy;
    ++j;
  });
  ++s.contacts_generation;
  scratch_.release();
  free_vector(from);
  ref_x_ = s.particles.col(s.p.x);
  ref_y_ = s.particles.col(s.p.y);
  ref_walls_.clear();
  for (const auto& w : s.flat_walls) {
    ref_walls_.push_back(w.point[0]);
    ref_walls_.push_back(w.point[1]);
  }
  built_ = true;
  s.quantities[rebuilds_q_].value += 1.0;
}

void VerletCollider::report(const Scene&, Report& r) const {
  r.add("skin", skin_, "m", "Verlet distance of the collider");
}

void VerletCollider::save_state(StateStore& st) const {
  st.put("ref_x", std::vector<double>(ref_x_.begin(), ref_x_.end()));
  st.put("ref_y", std::vector<double>(ref_y_.begin(), ref_y_.end()));
  st.put("ref_walls", ref_walls_);
  st.put("built", std::vector<std::int64_t>{built_ ? 1 : 0});
  st.put("rebuilds", std::vector<std::int64_t>{rebuilds_});
}

void VerletCollider::load_state(const StateStore& st) {
  const std::vector<double>&rx = st.real("ref_x"), &ry = st.real("ref_y");
  ref_x_.assign(rx.begin(), rx.end());
  ref_y_.assign(ry.begin(), ry.end());
  ref_walls_ = st.real("ref_walls");
  built_ = st.ints("built").at(0) != 0;
  rebuilds_ = st.has("rebuilds") ? st.ints("rebuilds").at(0) : 0;
  // The count is published as a double, exact up to 2^53: a larger or negative
  // one is a corrupt file, and refusing it keeps ++rebuilds_ from overflowing.
  if (rebuilds_ < 0 || rebuilds_ > (std::int64_t{1} << 53))
    throw Error("verlet_collider: rebuild count " + std::to_string(rebuilds_) + " is outside [0, 2^53]");
  // needs_rebuild() reads ref_x and ref_y side by side, ref_walls in pairs.
  if (ref_x_.size() != ref_y_.size() || ref_walls_.size() % 2 != 0)
    throw Error("verlet_collider: reference positions of inconsistent lengths (ref_x " + std::to_string(ref_x_.size()) +
                ", ref_y " + std::to_string(ref_y_.size()) + ", ref_walls " + std::to_string(ref_walls_.size()) + ")");
}

}  // namespace gouge::collider
