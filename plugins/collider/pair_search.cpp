#include "pair_search.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"

#include <omp.h>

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
  double lo;    // grid origin (non-periodic axis)
  int cells;
  double width;
};

Axis make_axis(bool periodic, double period, const std::vector<double>& pos, double h) {
  Axis a{periodic, period, 0.0, 1, 1.0};
  if (periodic) {
    a.cells = std::max(1, static_cast<int>(std::floor(period / h)));
    a.width = period / a.cells;
    return a;
  }
  double lo = pos.empty() ? 0.0 : *std::min_element(pos.begin(), pos.end());
  double hi = pos.empty() ? 0.0 : *std::max_element(pos.begin(), pos.end());
  a.lo = lo;
  a.width = h;
  a.cells = std::max(1, static_cast<int>(std::floor((hi - lo) / h)) + 1);
  return a;
}

// Cell of a coordinate and, for a periodic axis, how many periods it is away
// from the primary cell (positions are not wrapped).
inline void locate(const Axis& a, double x, int& cell, std::int32_t& wraps) {
  if (a.periodic) {
    double k = std::floor(x / a.period);
    double xw = x - k * a.period;
    cell = std::min(a.cells - 1, std::max(0, static_cast<int>(xw / a.width)));
    wraps = static_cast<std::int32_t>(k);
  } else {
    cell = std::min(a.cells - 1, std::max(0, static_cast<int>((x - a.lo) / a.width)));
    wraps = 0;
  }
}

// The pair (i, j) with j's image (sx, sy), written from the lower uid (from
// the lower row for equal uids: a table built without uids, in tests).
inline Pair oriented(const std::vector<std::int32_t>& uid, std::int32_t i, std::int32_t j, std::int32_t sx, std::int32_t sy) {
  const bool keep = uid[i] != uid[j] ? uid[i] < uid[j] : i < j;
  return keep ? Pair{i, j, sx, sy} : Pair{j, i, -sx, -sy};
}

// Interleaves the bits of two cell indices (Z-order).
inline std::uint64_t morton(std::uint32_t a, std::uint32_t b) {
  auto spread = [](std::uint64_t v) {
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
  };
  return spread(a) | (spread(b) << 1);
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
  std::vector<std::pair<std::uint64_t, std::int32_t>> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    int cx, cy;
    std::int32_t wx, wy;
    locate(X, x[i], cx, wx);
    locate(Y, y[i], cy, wy);
    key[i] = {morton(static_cast<std::uint32_t>(cx), static_cast<std::uint32_t>(cy)), static_cast<std::int32_t>(i)};
  }
  std::sort(key.begin(), key.end());
  for (std::size_t i = 0; i < n; ++i) order[i] = key[i].second;
  return order;
}

std::vector<Pair> find_pairs(const Scene& s, double skin) {
  PairSearchScratch scratch;
  std::vector<Pair> pairs;
  find_pairs(s, skin, scratch, pairs);
  return pairs;
}

void find_pairs(const Scene& s, double skin, PairSearchScratch& ws, std::vector<Pair>& pairs) {
  const auto& P = s.particles;
  const std::size_t n = P.size();
  const auto& x = P.col(s.p.x);
  const auto& y = P.col(s.p.y);
  const auto& r = P.col(s.p.radius);
  const auto& uid = P.col(s.p.uid);
  pairs.clear();
  if (n == 0) return;
  kinematic_flags(s, ws.kinematic);
  const std::vector<char>& kinematic = ws.kinematic;
  const double rmax = *std::max_element(r.begin(), r.end());
  const double h = 2.0 * rmax + skin;
  for (int ax = 0; ax < 2; ++ax)
    if (s.cell.periodic(ax) && s.cell.period[ax] <= h)
      throw Error(std::string("the periodic length along ") + (ax ? "y" : "x") + " (" + std::to_string(s.cell.period[ax]) +
                  " m) must exceed the largest diameter plus the skin (" + std::to_string(h) +
                  " m), or a disk would touch its own image");
  const Axis X = make_axis(s.cell.periodic(0), s.cell.period[0], x, h);
  const Axis Y = make_axis(s.cell.periodic(1), s.cell.period[1], y, h);

  // Bin particles: counting sort into cells (CSR).
  auto& cx = ws.cx;
  auto& cy = ws.cy;
  auto& kx = ws.kx;
  auto& ky = ws.ky;
  auto& start = ws.start;
  auto& items = ws.items;
  cx.resize(n);
  cy.resize(n);
  kx.resize(n);
  ky.resize(n);
  items.resize(n);
  const std::size_t ncell = static_cast<std::size_t>(X.cells) * static_cast<std::size_t>(Y.cells);
  start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    locate(X, x[i], cx[i], kx[i]);
    locate(Y, y[i], cy[i], ky[i]);
    ++start[static_cast<std::size_t>(cy[i]) * X.cells + cx[i] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start[c + 1] += start[c];
  {
    auto& fill = ws.fill;
    fill.assign(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) items[fill[static_cast<std::size_t>(cy[i]) * X.cells + cx[i]]++] = static_cast<std::int32_t>(i);
  }

  const double Lx = s.cell.period[0], Ly = s.cell.period[1];
  // A half stencil when every periodic axis has at least 3 cells: the disk's
  // own cell (pairs from the lower row) and the four forward neighbours, so
  // each pair of cells is searched once. With 1 or 2 cells along a periodic
  // axis several offsets reach the same cell through different images (which
  // are different pairs): then the full 3x3 stencil, from the lower row.
  constexpr int kHalf[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  constexpr int kFull[9][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
  const bool half = (!X.periodic || X.cells >= 3) && (!Y.periodic || Y.cells >= 3);
  const int (*stencil)[2] = half ? kHalf : kFull;
  const int stencil_size = half ? 5 : 9;
  // In parallel, each thread listing into its own vector: the lists are
  // sorted afterwards, so the result does not depend on the thread count.
  auto& local = ws.local;
  local.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
  std::vector<Pair>& found = local[static_cast<std::size_t>(omp_get_thread_num())];
  found.clear();
  // A dense 2D packing lists ~2.5 pairs per disk: reserve, do not regrow.
  found.reserve(3 * n / local.size() + 16);
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    for (int t = 0; t < stencil_size; ++t) {
      const int dx = stencil[t][0], dy = stencil[t][1];
      int ny = cy[i] + dy, oy = 0;
      if (Y.periodic) {
        oy = ny < 0 ? -1 : (ny >= Y.cells ? 1 : 0);
        ny -= oy * Y.cells;
      } else if (ny < 0 || ny >= Y.cells) {
        continue;
      }
      {
        int nx = cx[i] + dx, ox = 0;
        if (X.periodic) {
          ox = nx < 0 ? -1 : (nx >= X.cells ? 1 : 0);
          nx -= ox * X.cells;
        } else if (nx < 0 || nx >= X.cells) {
          continue;
        }
        const bool lower_row_only = !half || (dx == 0 && dy == 0);
        const std::size_t c = static_cast<std::size_t>(ny) * X.cells + nx;
        for (std::int32_t k = start[c]; k < start[c + 1]; ++k) {
          const std::int32_t j = items[k];
          if (lower_row_only && static_cast<std::size_t>(j) <= i) continue;
          if (kinematic[i] && kinematic[j]) continue;
          const std::int32_t sx = X.periodic ? ox + kx[i] - kx[j] : 0;
          const std::int32_t sy = Y.periodic ? oy + ky[i] - ky[j] : 0;
          const double ddx = x[j] + sx * Lx - x[i], ddy = y[j] + sy * Ly - y[i];
          const double cut = r[i] + r[j] + skin;
          if (ddx * ddx + ddy * ddy < cut * cut) found.push_back(oriented(uid, static_cast<std::int32_t>(i), j, sx, sy));
        }
      }
    }
    for (std::size_t w = 0; w < s.flat_walls.size(); ++w) {
      const FlatWall& fw = s.flat_walls[w];
      const double dist = (x[i] - fw.point[0]) * fw.normal[0] + (y[i] - fw.point[1]) * fw.normal[1];
      if (dist < r[i] + skin) found.push_back(Pair{static_cast<std::int32_t>(i), -static_cast<std::int32_t>(w) - 1, 0, 0});
    }
  }
  }
  // The threads' lists in thread order, read in place (no concatenated copy:
  // at 1e6 disks that would be 40 bytes per disk more to keep resident).
  std::vector<std::size_t> offset(local.size() + 1, 0);
  for (std::size_t t = 0; t < local.size(); ++t) offset[t + 1] = offset[t] + local[t].size();
  auto listed = [&](std::size_t k) -> const Pair& {
    std::size_t t = 0;
    while (k >= offset[t + 1]) ++t;
    return local[t][k - offset[t]];
  };
  order_by_pair(offset.back(), n, listed, ws.order, ws.start, ws.fill);
  pairs.resize(offset.back());
  for (std::size_t k = 0; k < ws.order.size(); ++k) pairs[k] = listed(static_cast<std::size_t>(ws.order[k]));
  // With 1 or 2 cells on a periodic axis the same image can be reached twice.
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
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
