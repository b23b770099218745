// Candidate pairs within a cutoff: a cell grid over the (per-axis periodic)
// domain. Positions are never wrapped; each pair carries the periodic image
// of its second particle, as YADE's cellDist. Used by verlet_collider and, in
// the tests, compared against a brute-force search.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gouge/scene.hpp"

namespace gouge::collider {

struct Pair {
  // Rows; for disks uid[id1] < uid[id2] (the orientation YADE's id1 < id2
  // gives, kept whatever order the rows are in); id2 = -(w+1) for flat wall w.
  std::int32_t id1, id2;
  std::int32_t sx, sy;    // image of particle 2: x2 + sx·period_x
  bool operator<(const Pair& o) const {
    if (id1 != o.id1) return id1 < o.id1;
    if (id2 != o.id2) return id2 < o.id2;
    if (sx != o.sx) return sx < o.sx;
    return sy < o.sy;
  }
  bool operator==(const Pair& o) const = default;
};

// A cell of the sparse grid and one of its stencil neighbours: the
// neighbour's row among the occupied cells (-1: empty), and the periodic
// image (ox, oy) it is reached through.
struct CellLink {
  std::int32_t cell;
  std::int16_t ox, oy;
};

// The search's working arrays. The collider releases them after each
// rebuild (release()): kept, they added ~100 B per disk at 1e6 disks to
// every step's memory, the contact law's included.
struct PairSearchScratch {
  std::vector<int> cx, cy;  // dense grid: each particle's cell
  std::vector<std::int32_t> kx, ky, start, fill, items, order;
  std::vector<char> kinematic;
  // Sparse grid, for particles spread far apart: the occupied cells'
  // coordinates, a hash table from coordinates to cell row, each particle's
  // cell row, each cell's stencil neighbours.
  std::vector<std::int64_t> cell_x, cell_y;
  std::vector<std::int32_t> slots, cell_of;
  std::vector<CellLink> links;
  std::vector<std::vector<Pair>> local;  // per thread
  // The search's result: local[t] holds found entries offset[t] ..
  // offset[t + 1] - 1, and `order` lists the entries in key order.
  std::vector<std::size_t> offset;
  const Pair& found(std::size_t k) const {
    std::size_t t = 0;
    while (k >= offset[t + 1]) ++t;
    return local[t][k - offset[t]];
  }
  // What the last search binned into: whether it used the sparse grid, and
  // how many cells it allocated (dense cells, or hash slots plus occupied
  // cells). O(N) whatever the extent; the tests check it.
  bool sparse = false;
  std::size_t cells = 0;
  bool dense_allowed = true;  // false: the sparse grid whatever the scene (for tests)
  std::size_t bytes() const;  // the arrays' allocated capacity
  std::size_t last_found = 0;  // entries the last search found (its lists' reserve)
  void release();              // frees every array (keeps dense_allowed, last_found)
  void release_grid();         // frees the binning's arrays (once the pairs are listed)
};

// Every disk pair (and disk-wall pair) whose surfaces are closer than
// `skin`: |x2 + shift - x1| < r1 + r2 + skin, sorted by (id1, id2, sx, sy),
// except pairs of two kinematic particles (x, y and rotation all blocked).
// O(N) time and memory for a bounded radius ratio, however far apart the
// particles are: a dense cell grid while it has at most a few cells per
// particle (compact layers), else a hashed grid of the occupied cells only.
// Written into `pairs`.
void find_pairs(const Scene& s, double skin, PairSearchScratch& scratch, std::vector<Pair>& pairs);
std::vector<Pair> find_pairs(const Scene& s, double skin);  // with a scratch of its own

// The same search without the sorted copy: the result stays in `scratch`,
// and for_each_found(scratch, f) calls f(pair) for each pair once, in key
// order. What the collider merges its table with (the copy was 39 B per
// disk more to keep resident at 1e6 disks).
void search_pairs(const Scene& s, double skin, PairSearchScratch& scratch);
template <class F>
void for_each_found(const PairSearchScratch& ws, F&& f) {
  const Pair* last = nullptr;
  for (std::int32_t k : ws.order) {
    const Pair& p = ws.found(static_cast<std::size_t>(k));
    if (last && *last == p) continue;  // with 1 or 2 cells on a periodic axis the same image can be reached twice
    f(p);
    last = &p;
  }
}

// The order of rows 0..m-1 that sorts their keys key(k) (a Pair) ascending,
// for keys whose id1 is a particle row below n: a counting sort by id1, then
// insertion sort within each particle's few pairs. O(m + n).
template <class KeyAt>
void order_by_pair(std::size_t m, std::size_t n, KeyAt key, std::vector<std::int32_t>& order,
                   std::vector<std::int32_t>& start, std::vector<std::int32_t>& fill) {
  start.assign(n + 1, 0);
  order.resize(m);
  for (std::size_t k = 0; k < m; ++k) ++start[static_cast<std::size_t>(key(k).id1) + 1];
  for (std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < m; ++k) order[static_cast<std::size_t>(fill[static_cast<std::size_t>(key(k).id1)]++)] = static_cast<std::int32_t>(k);
  for (std::size_t i = 0; i < n; ++i)
    for (std::int32_t a = start[i] + 1; a < start[i + 1]; ++a) {
      const std::int32_t v = order[a];
      const Pair kv = key(static_cast<std::size_t>(v));
      std::int32_t b = a - 1;
      while (b >= start[i] && kv < key(static_cast<std::size_t>(order[b]))) {
        order[b + 1] = order[b];
        --b;
      }
      order[b + 1] = v;
    }
}

// A spatial order of the particles, in the cells of the grid find_pairs
// uses: strips of cells across the domain's long axis, taken along it, each
// strip's cells in order across (ties by row). A layer is one band of strips
// (the short axis up to kOrderBandCells cells); a wider domain is cut into
// bands of that many cells across, one after another. After
// Scene::permute_particles(order), a particle's neighbours are within the
// rows of its strip and the two beside it (a layer of 1e6 disks: 99.9 % of
// pairs within 86 rows, where Morton order of the same cells put 1 % beyond
// 1880 and the tail at ~3000): the contact law's particle-2 reads and the
// force reduction's id2 rows stay in L1 and L2 (docs/performance.md, ninth
// session). Pairs across a band's edge, or across a periodic seam of the
// long axis, are far apart in rows: a band's edge holds 1 in kOrderBandCells.
constexpr std::uint64_t kOrderBandCells = 256;
std::vector<std::int32_t> spatial_order(const Scene& s, double skin);

// The same by brute force over all pairs and images (for tests).
std::vector<Pair> find_pairs_brute_force(const Scene& s, double skin);

}  // namespace gouge::collider
