#include "pair_search.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"
#include "gouge/thread_team.hpp"

namespace gouge::collider {
namespace {

// Particles whose x, y and rotation are all blocked move only as they are
// told (wall disks): two of them never need a contact (YADE's mayCollide).
void kinematic_flags(const Scene& s, std::vector<char>& k) {
  const auto& d = s.particles.col(s.p.dofs);
  k.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) k[i] = (d[i] & (dof::x | dof::y | dof::rz)) == (dof::x | dof::y | dof::rz);
}

struct Axis {
  bool periodic;
  double period;
  double lo;           // grid origin (non-periodic axis)
  std::int64_t cells;  // periodic: cells per period; else cells spanning the particles
  double width;
};

// Far beyond any real extent, and small enough that a cell index plus or
// minus one, or a cell count times an image, never overflows.
constexpr double kMaxAxisCells = 4.0e18;

// The dense grid is used while it has at most this many cells per particle,
// plus a few for tiny scenes; beyond, the sparse grid. A compact layer has
// about 0.5 cells per disk. Measured on the 1e5-disk layer: an empty dense
// cell costs ~2 ns (cleared, summed, copied), the sparse grid's hashing ~25 ns
// more per particle, so the dense grid stays the faster one up to ~15 cells
// per particle. This bound is what keeps the dense grid's memory and time O(N).
constexpr double kDenseCellsPerParticle = 8.0;
constexpr double kDenseCellsMin = 1024.0;

// floor(q) as a cell count, at most kMaxAxisCells (NaN: 0).
inline std::int64_t whole_cells(double q) {
  return q >= 0.0 ? static_cast<std::int64_t>(std::floor(std::min(q, kMaxAxisCells))) : 0;
}

Axis make_axis(bool periodic, double period, const Column<double>& pos, double h) {
  Axis a{periodic, period, 0.0, 1, 1.0};
  if (periodic) {
    a.cells = std::max<std::int64_t>(1, whole_cells(period / h));
    a.width = period / static_cast<double>(a.cells);
    return a;
  }
  double lo = pos.empty() ? 0.0 : *std::min_element(pos.begin(), pos.end());
  double hi = pos.empty() ? 0.0 : *std::max_element(pos.begin(), pos.end());
  a.lo = lo;
  a.width = h;
  a.cells = whole_cells((hi - lo) / h) + 1;
  return a;
}

// The cell of coordinate q (in cell widths from the origin), clamped into
// [0, cells): converting out of range, or NaN, would be undefined.
inline std::int64_t clamp_cell(double q, std::int64_t cells) {
  if (!(q > 0.0)) return 0;
  if (q >= static_cast<double>(cells - 1)) return cells - 1;
  return static_cast<std::int64_t>(q);
}

// Cell of a coordinate and, for a periodic axis, how many periods it is away
// from the primary cell (positions are not wrapped).
inline void locate(const Axis& a, double x, std::int64_t& cell, std::int32_t& wraps) {
  if (a.periodic) {
    double k = std::floor(x / a.period);
    double xw = x - k * a.period;
    cell = clamp_cell(xw / a.width, a.cells);
    wraps = static_cast<std::int32_t>(k);
  } else {
    cell = clamp_cell((x - a.lo) / a.width, a.cells);
    wraps = 0;
  }
}

// For a periodic axis, brings a cell index one step outside [0, cells) back
// in and returns the image (-1, 0, 1) it is reached through. A non-periodic
// index is left as it is: no cell lies outside, so none will be found.
inline int wrap(const Axis& a, std::int64_t& g) {
  if (!a.periodic) return 0;
  const int o = g < 0 ? -1 : (g >= a.cells ? 1 : 0);
  g -= o * a.cells;
  return o;
}

// The neighbour cells a particle searches. A half stencil when every
// periodic axis has at least 3 cells: the disk's own cell (pairs from the
// lower row) and the four forward neighbours, so each pair of cells is
// searched once. With 1 or 2 cells along a periodic axis several offsets
// reach the same cell through different images (which are different pairs):
// then the full 3x3 stencil, from the lower row.
struct Stencil {
  const int (*offset)[2];
  int size;
  bool half;
};

Stencil stencil_for(const Axis& X, const Axis& Y) {
  static constexpr int kHalf[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  static constexpr int kFull[9][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const bool half = (!X.periodic || X.cells >= 3) && (!Y.periodic || Y.cells >= 3);
  return half ? Stencil{kHalf, 5, true} : Stencil{kFull, 9, false};
}

// Counting sort of the particles into cells (CSR): cell c holds
// items[start[c] .. start[c+1]), in row order. cell(i) is particle i's cell.
template <class CellOf>
void bin_particles(std::size_t n, std::size_t ncell, CellOf cell, PairSearchScratch& ws) {
  ws.start.assign(ncell + 1, 0);
  ws.items.resize(n);
  for (std::size_t i = 0; i < n; ++i) ++ws.start[cell(i) + 1];
  for (std::size_t c = 0; c < ncell; ++c) ws.start[c + 1] += ws.start[c];
  ws.fill.assign(ws.start.begin(), ws.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) ws.items[ws.fill[cell(i)]++] = static_cast<std::int32_t>(i);
}

// The dense grid: every cell of the particles' extent (periodic axes: of the
// period), row-major; a cell's neighbours found by arithmetic.
struct DenseGrid {
  bool px, py;
  int nx_cells, ny_cells;
  const int* cx;
  const int* cy;

  // The cell at offset (dx, dy) from particle i's and the image (ox, oy) it
  // is reached through; false past a non-periodic edge.
  bool neighbour(std::size_t i, int /*t*/, int dx, int dy, std::size_t& c, int& ox, int& oy) const {
    int ny = cy[i] + dy;
    oy = 0;
    if (py) {
      oy = ny < 0 ? -1 : (ny >= ny_cells ? 1 : 0);
      ny -= oy * ny_cells;
    } else if (ny < 0 || ny >= ny_cells) {
      return false;
    }
    int nx = cx[i] + dx;
    ox = 0;
    if (px) {
      ox = nx < 0 ? -1 : (nx >= nx_cells ? 1 : 0);
      nx -= ox * nx_cells;
    } else if (nx < 0 || nx >= nx_cells) {
      return false;
    }
    c = static_cast<std::size_t>(ny) * static_cast<std::size_t>(nx_cells) + static_cast<std::size_t>(nx);
    return true;
  }
};

bool dense_grid_fits(const Axis& X, const Axis& Y, std::size_t n) {
  return static_cast<double>(X.cells) * static_cast<double>(Y.cells) <=
         kDenseCellsPerParticle * static_cast<double>(n) + kDenseCellsMin;
}

void bin_dense(const Axis& X, const Axis& Y, const Column<double>& x, const Column<double>& y,
               PairSearchScratch& ws) {
  const std::size_t n = x.size();
  ws.cx.resize(n);
  ws.cy.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t gx, gy;
    locate(X, x[i], gx, ws.kx[i]);
    locate(Y, y[i], gy, ws.ky[i]);
    ws.cx[i] = static_cast<int>(gx);  // dense_grid_fits: fewer cells than an int holds
    ws.cy[i] = static_cast<int>(gy);
  }
  const std::size_t ncx = static_cast<std::size_t>(X.cells);
  const std::size_t ncell = ncx * static_cast<std::size_t>(Y.cells);
  const auto& cx = ws.cx;
  const auto& cy = ws.cy;
  bin_particles(n, ncell, [&](std::size_t i) { return static_cast<std::size_t>(cy[i]) * ncx + static_cast<std::size_t>(cx[i]); }, ws);
  ws.sparse = false;
  ws.cells = ncell;
}

// The sparse grid: only the occupied cells, found from their coordinates by
// an open-addressing hash table (linear probing, at most half full), so its
// size is O(N) however far apart the particles are. Each cell's stencil
// neighbours are looked up once per cell, not once per particle.
struct SparseGrid {
  const std::int32_t* cell_of;
  const CellLink* links;
  std::size_t stencil_size;

  bool neighbour(std::size_t i, int t, int /*dx*/, int /*dy*/, std::size_t& c, int& ox, int& oy) const {
    const CellLink& l = links[static_cast<std::size_t>(cell_of[i]) * stencil_size + static_cast<std::size_t>(t)];
    if (l.cell < 0) return false;
    c = static_cast<std::size_t>(l.cell);
    ox = l.ox;
    oy = l.oy;
    return true;
  }
};

// The table is indexed by the hash's low bits, and the low bits of a product
// depend only on the factors' low bits: the shifts fold the high bits in, or
// cells a multiple of the table size apart would all share a slot.
inline std::size_t cell_hash(std::int64_t gx, std::int64_t gy) {
  std::uint64_t h = static_cast<std::uint64_t>(gx) * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint64_t>(gy) * 0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 32;
  h *= 0xD6E8FEB86659FD93ULL;
  h ^= h >> 32;
  return static_cast<std::size_t>(h);
}

// The row of cell (gx, gy) among the occupied cells, or -1; `slot` is left
// where the cell is, or where it would go.
inline std::int32_t find_cell(const PairSearchScratch& ws, std::int64_t gx, std::int64_t gy, std::size_t& slot) {
  const std::size_t mask = ws.slots.size() - 1;
  for (slot = cell_hash(gx, gy) & mask;; slot = (slot + 1) & mask) {
    const std::int32_t c = ws.slots[slot];
    if (c < 0 || (ws.cell_x[static_cast<std::size_t>(c)] == gx && ws.cell_y[static_cast<std::size_t>(c)] == gy)) return c;
  }
}

// Numbers the occupied cells in the order particles first land in them, then
// bins the particles into them as the dense grid does.
void bin_sparse(const Axis& X, const Axis& Y, const Column<double>& x, const Column<double>& y,
                PairSearchScratch& ws) {
  const std::size_t n = x.size();
  std::size_t nslot = 16;
  while (nslot < 2 * n) nslot *= 2;
  ws.slots.assign(nslot, -1);
  ws.cell_x.clear();
  ws.cell_y.clear();
  ws.cell_of.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t gx, gy;
    locate(X, x[i], gx, ws.kx[i]);
    locate(Y, y[i], gy, ws.ky[i]);
    std::size_t slot;
    std::int32_t c = find_cell(ws, gx, gy, slot);
    if (c < 0) {
      c = static_cast<std::int32_t>(ws.cell_x.size());
      ws.slots[slot] = c;
      ws.cell_x.push_back(gx);
      ws.cell_y.push_back(gy);
    }
    ws.cell_of[i] = c;
  }
  const auto& cell_of = ws.cell_of;
  bin_particles(n, ws.cell_x.size(), [&](std::size_t i) { return static_cast<std::size_t>(cell_of[i]); }, ws);
  ws.sparse = true;
  ws.cells = nslot + ws.cell_x.size();
}

// Each occupied cell's stencil neighbours, looked up once per cell: the
// particle loop then reads them where the dense grid computes them. A
// neighbour past a non-periodic edge is simply not found.
void link_cells(const Axis& X, const Axis& Y, const Stencil& st, PairSearchScratch& ws) {
  const std::size_t ncell = ws.cell_x.size();
  const std::size_t m = static_cast<std::size_t>(st.size);
  ws.links.resize(ncell * m);
  for (std::size_t c = 0; c < ncell; ++c)
    for (std::size_t t = 0; t < m; ++t) {
      std::int64_t gx = ws.cell_x[c] + st.offset[t][0], gy = ws.cell_y[c] + st.offset[t][1];
      const int ox = wrap(X, gx), oy = wrap(Y, gy);
      std::size_t slot;
      ws.links[c * m + t] = CellLink{find_cell(ws, gx, gy, slot), static_cast<std::int16_t>(ox), static_cast<std::int16_t>(oy)};
    }
}

// The pair (i, j) with j's image (sx, sy), written from the lower uid (from
// the lower row for equal uids: a table built without uids, in tests).
inline Pair oriented(const Column<std::int32_t>& uid, std::int32_t i, std::int32_t j, std::int32_t sx, std::int32_t sy) {
  const bool keep = uid[i] != uid[j] ? uid[i] < uid[j] : i < j;
  return keep ? Pair{i, j, sx, sy} : Pair{j, i, -sx, -sy};
}

}  // namespace

std::vector<std::int32_t> spatial_order(const Scene& s, double skin) {
  const auto& x = s.particles.col(s.p.x);
  const auto& y = s.particles.col(s.p.y);
  const auto& r = s.particles.col(s.p.radius);
  const std::size_t n = x.size();
  std::vector<std::int32_t> order(n);
  if (n == 0) return order;
  const double h = 2.0 * *std::max_element(r.begin(), r.end()) + skin;
  const Axis X = make_axis(s.cell.periodic(0), s.cell.period[0], x, h);
  const Axis Y = make_axis(s.cell.periodic(1), s.cell.period[1], y, h);
  const bool x_long = X.cells >= Y.cells;
  const auto long_cells = static_cast<std::uint64_t>(x_long ? X.cells : Y.cells);
  // (band, cell along the long axis, cell across within the band, row).
  struct Key {
    std::uint64_t strip;  // band · long_cells + long cell (wraps beyond 2^64 cells: still an order)
    std::uint32_t across;
    std::int32_t row;
    bool operator<(const Key& o) const {
      return strip != o.strip ? strip < o.strip : across != o.across ? across < o.across : row < o.row;
    }
  };
  std::vector<Key> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::int64_t cx, cy;
    std::int32_t wx, wy;
    locate(X, x[i], cx, wx);
    locate(Y, y[i], cy, wy);
    const auto along = static_cast<std::uint64_t>(x_long ? cx : cy), across = static_cast<std::uint64_t>(x_long ? cy : cx);
    key[i] = {(across / kOrderBandCells) * long_cells + along, static_cast<std::uint32_t>(across % kOrderBandCells),
              static_cast<std::int32_t>(i)};
  }
  std::sort(key.begin(), key.end());
  for (std::size_t i = 0; i < n; ++i) order[i] = key[i].row;
  return order;
}

std::vector<Pair> find_pairs(const Scene& s, double skin) {
  PairSearchScratch scratch;
  std::vector<Pair> pairs;
  find_pairs(s, skin, scratch, pairs);
  return pairs;
}

std::size_t PairSearchScratch::bytes() const {
  auto b = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t sum = b(cx) + b(cy) + b(kx) + b(ky) + b(start) + b(fill) + b(items) + b(order) + b(kinematic) +
                    b(cell_x) + b(cell_y) + b(slots) + b(cell_of) + b(links) + b(local);
  for (const auto& l : local) sum += b(l);
  return sum;
}

void PairSearchScratch::release() {
  const bool dense = dense_allowed;
  const std::size_t found = last_found;
  *this = PairSearchScratch();
  dense_allowed = dense;
  last_found = found;
}

void PairSearchScratch::release_grid() {
  free_vector(cx), free_vector(cy), free_vector(kx), free_vector(ky), free_vector(start), free_vector(fill);
  free_vector(items), free_vector(kinematic), free_vector(cell_x), free_vector(cell_y), free_vector(slots);
  free_vector(cell_of), free_vector(links);
}

namespace {

// Every candidate pair of the binned particles, into the per-thread lists
// ws.local, in parallel: each thread lists into its own vector, and the lists
// are sorted afterwards, so the result does not depend on the thread count.
// Grid says where each stencil offset of a particle's cell lands.
template <class Grid>
void list_pairs(const Scene& s, double skin, const Grid& grid, const Stencil& st, PairSearchScratch& ws) {
  const auto& P = s.particles;
  const std::size_t n = P.size();
  // Raw pointers, here and in the grids: through vector references the
  // compiler reloads each array's address after every push_back (measured:
  // 5 % of the whole search for the dense grid's cell indices alone).
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  const double* r = P.col(s.p.radius).data();
  const auto& uid = P.col(s.p.uid);
  const char* kinematic = ws.kinematic.data();
  const std::int32_t* kx = ws.kx.data();
  const std::int32_t* ky = ws.ky.data();
  const std::int32_t* start = ws.start.data();
  const std::int32_t* items = ws.items.data();
  const bool px = s.cell.periodic(0), py = s.cell.periodic(1);
  const double Lx = s.cell.period[0], Ly = s.cell.period[1];
  auto& local = ws.local;
  ThreadTeam& tm = team();
  local.resize(static_cast<std::size_t>(tm.width()));
  tm.run([&](int me, int nt) {
  std::vector<Pair>& found = local[static_cast<std::size_t>(me)];
  found.clear();
  // Reserved, not regrown (a doubling is 16 B per pair more at the rebuild's
  // peak): as many as the last search found and a little room, or, the
  // first time, 3 per disk (a dense 2D packing lists ~2.5).
  const std::size_t expect = ws.last_found > 0 ? ws.last_found + ws.last_found / 32 : 3 * n;
  found.reserve(expect / local.size() + 16);
  // The particles in even contiguous ranges (schedule(static)); the lists
  // are merged by key, so the split decides nothing.
  const std::size_t i_lo = n * static_cast<std::size_t>(me) / static_cast<std::size_t>(nt);
  const std::size_t i_hi = n * static_cast<std::size_t>(me + 1) / static_cast<std::size_t>(nt);
  for (std::size_t i = i_lo; i < i_hi; ++i) {
    for (int t = 0; t < st.size; ++t) {
      const int dx = st.offset[t][0], dy = st.offset[t][1];
      std::size_t c;
      int ox, oy;
      if (!grid.neighbour(i, t, dx, dy, c, ox, oy)) continue;
      const bool lower_row_only = !st.half || (dx == 0 && dy == 0);
      for (std::int32_t k = start[c]; k < start[c + 1]; ++k) {
        const std::int32_t j = items[k];
        if (lower_row_only && static_cast<std::size_t>(j) <= i) continue;
        if (kinematic[i] && kinematic[j]) continue;
        const std::int32_t sx = px ? ox + kx[i] - kx[j] : 0;
        const std::int32_t sy = py ? oy + ky[i] - ky[j] : 0;
        const double ddx = x[j] + sx * Lx - x[i], ddy = y[j] + sy * Ly - y[i];
        const double cut = r[i] + r[j] + skin;
        if (ddx * ddx + ddy * ddy < cut * cut) found.push_back(oriented(uid, static_cast<std::int32_t>(i), j, sx, sy));
      }
    }
    for (std::size_t w = 0; w < s.flat_walls.size(); ++w) {
      const FlatWall& fw = s.flat_walls[w];
      const double dist = (x[i] - fw.point[0]) * fw.normal[0] + (y[i] - fw.point[1]) * fw.normal[1];
      if (dist < r[i] + skin) found.push_back(Pair{static_cast<std::int32_t>(i), -static_cast<std::int32_t>(w) - 1, 0, 0});
    }
  }
  });
}

// The order of the threads' lists by key (read in place: no concatenated
// copy). The grid's arrays are dead by then and go first, so that they and
// the order's are not held at once.
void order_lists(std::size_t n, PairSearchScratch& ws) {
  const auto& local = ws.local;
  ws.offset.assign(local.size() + 1, 0);
  for (std::size_t t = 0; t < local.size(); ++t) ws.offset[t + 1] = ws.offset[t] + local[t].size();
  ws.last_found = ws.offset.back();
  ws.release_grid();
  order_by_pair(ws.offset.back(), n, [&](std::size_t k) -> const Pair& { return ws.found(k); }, ws.order, ws.start,
                ws.fill);
  free_vector(ws.start);  // order_by_pair's counts, dead now
  free_vector(ws.fill);
}

}  // namespace

void find_pairs(const Scene& s, double skin, PairSearchScratch& ws, std::vector<Pair>& pairs) {
  search_pairs(s, skin, ws);
  pairs.clear();
  for_each_found(ws, [&](const Pair& p) { pairs.push_back(p); });
}

void search_pairs(const Scene& s, double skin, PairSearchScratch& ws) {
  const auto& P = s.particles;
  const std::size_t n = P.size();
  const auto& x = P.col(s.p.x);
  const auto& y = P.col(s.p.y);
  const auto& r = P.col(s.p.radius);
  ws.offset.assign(1, 0);
  ws.order.clear();
  if (n == 0) return;
  kinematic_flags(s, ws.kinematic);
  const double rmax = *std::max_element(r.begin(), r.end());
  const double h = 2.0 * rmax + skin;
  for (int ax = 0; ax < 2; ++ax)
    if (s.cell.periodic(ax) && s.cell.period[ax] <= h)
      throw Error(std::string("the periodic length along ") + (ax ? "y" : "x") + " (" + std::to_string(s.cell.period[ax]) +
                  " m) must exceed the largest diameter plus the skin (" + std::to_string(h) +
                  " m), or a disk would touch its own image");
  const Axis X = make_axis(s.cell.periodic(0), s.cell.period[0], x, h);
  const Axis Y = make_axis(s.cell.periodic(1), s.cell.period[1], y, h);
  const Stencil st = stencil_for(X, Y);
  ws.kx.resize(n);
  ws.ky.resize(n);
  // Either grid reaches every pair within the cutoff, so the sorted pairs are
  // the same whichever is used.
  if (ws.dense_allowed && dense_grid_fits(X, Y, n)) {
    bin_dense(X, Y, x, y, ws);
    const DenseGrid grid{X.periodic, Y.periodic, static_cast<int>(X.cells), static_cast<int>(Y.cells), ws.cx.data(), ws.cy.data()};
    list_pairs(s, skin, grid, st, ws);
  } else {
    bin_sparse(X, Y, x, y, ws);
    link_cells(X, Y, st, ws);
    const SparseGrid grid{ws.cell_of.data(), ws.links.data(), static_cast<std::size_t>(st.size)};
    list_pairs(s, skin, grid, st, ws);
  }
  order_lists(n, ws);
}

std::vector<Pair> find_pairs_brute_force(const Scene& s, double skin) {
  const auto& P = s.particles;
  const std::size_t n = P.size();
  const auto& x = P.col(s.p.x);
  const auto& y = P.col(s.p.y);
  const auto& r = P.col(s.p.radius);
  const double Lx = s.cell.period[0], Ly = s.cell.period[1];
  const auto& uid = P.col(s.p.uid);
  std::vector<Pair> pairs;
  std::vector<char> kinematic;
  kinematic_flags(s, kinematic);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (kinematic[i] && kinematic[j]) continue;
      // Every image within reach, found by rounding the separation.
      const int kx_range = s.cell.periodic(0) ? 1 : 0, ky_range = s.cell.periodic(1) ? 1 : 0;
      const std::int32_t bx = s.cell.periodic(0) ? static_cast<std::int32_t>(std::lround((x[i] - x[j]) / Lx)) : 0;
      const std::int32_t by = s.cell.periodic(1) ? static_cast<std::int32_t>(std::lround((y[i] - y[j]) / Ly)) : 0;
      for (int ax = -kx_range; ax <= kx_range; ++ax)
        for (int ay = -ky_range; ay <= ky_range; ++ay) {
          const std::int32_t sx = bx + ax, sy = by + ay;
          const double ddx = x[j] + sx * Lx - x[i], ddy = y[j] + sy * Ly - y[i];
          const double cut = r[i] + r[j] + skin;
          if (ddx * ddx + ddy * ddy < cut * cut)
            pairs.push_back(oriented(uid, static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), sx, sy));
        }
    }
    for (std::size_t w = 0; w < s.flat_walls.size(); ++w) {
      const FlatWall& fw = s.flat_walls[w];
      const double dist = (x[i] - fw.point[0]) * fw.normal[0] + (y[i] - fw.point[1]) * fw.normal[1];
      if (dist < r[i] + skin) pairs.push_back(Pair{static_cast<std::int32_t>(i), -static_cast<std::int32_t>(w) - 1, 0, 0});
    }
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace gouge::collider
