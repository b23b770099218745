// The two-lane arithmetic of core/include/gouge/lanes.hpp against the
// one-lane (plain double) form, bit for bit: the batched contact law relies
// on a contact giving the same bits whether it falls in a two-row step or in
// a batch's odd last row.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "gouge/lanes.hpp"

namespace {
using gouge::lanes::P2;
using gouge::lanes::S;

std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

// Values over many scales, both signs, zeros, and the odd special value.
std::vector<double> samples() {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-40, 40);
  std::vector<double> v = {0.0, -0.0, 1.0, -1.0, 1e-300, std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 4000; ++i) v.push_back(std::ldexp(mant(rng), expo(rng)));
  return v;
}

double lane(P2::V v, int l) {
  double out[2];
  P2::store(out, v);
  return out[l];
}

TEST(Lanes, TwoLaneArithmeticHasTheScalarBits) {
  const std::vector<double> v = samples();
  const std::size_t n = v.size() - 3;
  for (std::size_t i = 0; i < n; i += 2) {
    const double a[2] = {v[i], v[i + 1]}, b[2] = {v[i + 2], v[i + 3]};
    const P2::V A = P2::load(a), B = P2::load(b);
    const P2::V sum = A + B, diff = A - B, prod = A * B, quot = A / B, neg = -A;
    const P2::V root = P2::sqrt(P2::V(std::fabs(a[0])) * A * A);  // non-negative arguments
    const P2::V sel = P2::select(P2::gt(A, B), A, B), sel_ge = P2::select(P2::ge(A, B), A, B);
    const P2::V sel_lt = P2::select(P2::lt(A, B), A, B), sel_ne = P2::select(P2::ne(A, B), A, B);
    for (int l = 0; l < 2; ++l) {
      const double x = a[l], y = b[l];
      EXPECT_EQ(bits(lane(sum, l)), bits(x + y));
      EXPECT_EQ(bits(lane(diff, l)), bits(x - y));
      EXPECT_EQ(bits(lane(prod, l)), bits(x * y));
      EXPECT_EQ(bits(lane(quot, l)), bits(x / y));
      EXPECT_EQ(bits(lane(neg, l)), bits(-x));
      EXPECT_EQ(bits(lane(root, l)), bits(S::sqrt(std::fabs(a[0]) * x * x)));
      EXPECT_EQ(bits(lane(sel, l)), bits(S::select(S::gt(x, y), x, y)));
      EXPECT_EQ(bits(lane(sel_ge, l)), bits(S::select(S::ge(x, y), x, y)));
      EXPECT_EQ(bits(lane(sel_lt, l)), bits(S::select(S::lt(x, y), x, y)));
      EXPECT_EQ(bits(lane(sel_ne, l)), bits(S::select(S::ne(x, y), x, y)));
    }
  }
}

TEST(Lanes, MasksCombineAsBooleans) {
  const double a[2] = {1.0, -1.0}, b[2] = {0.0, 0.0};
  const P2::V A = P2::load(a), B = P2::load(b), one = P2::set(1.0), zero = P2::set(0.0);
  const P2::M pos = P2::gt(A, B), neg = P2::lt(A, B);
  auto as_double = [&](P2::M m, int l) { return lane(P2::select(m, one, zero), l); };
  EXPECT_EQ(as_double(pos, 0), 1.0);
  EXPECT_EQ(as_double(pos, 1), 0.0);
  EXPECT_EQ(as_double(P2::not_(pos), 0), 0.0);
  EXPECT_EQ(as_double(P2::not_(pos), 1), 1.0);
  EXPECT_EQ(as_double(P2::and_(pos, neg), 0), 0.0);
  EXPECT_EQ(as_double(P2::or_(pos, neg), 1), 1.0);
  EXPECT_EQ(as_double(P2::select_m(pos, neg, pos), 0), 0.0);  // lane 0: pos is set, takes neg (0)
  EXPECT_EQ(as_double(P2::select_m(pos, neg, pos), 1), 0.0);  // lane 1: takes pos (0)
}

TEST(Lanes, GatherAndIntegerColumnsRoundTrip) {
  const double base[5] = {10.0, 11.0, 12.0, 13.0, 14.0};
  const std::int32_t idx[2] = {3, 1};
  const P2::V g = P2::gather(base, idx);
  EXPECT_EQ(lane(g, 0), 13.0);
  EXPECT_EQ(lane(g, 1), 11.0);
  const std::int32_t flags[4] = {-1, 1, 0, 7};
  std::int32_t out[4] = {5, 5, 5, 5};
  P2::store_i32(out + 1, P2::load_i32(flags));  // writes two ints, no more
  EXPECT_EQ(out[0], 5);
  EXPECT_EQ(out[1], -1);
  EXPECT_EQ(out[2], 1);
  EXPECT_EQ(out[3], 5);
  EXPECT_EQ(S::load_i32(flags + 3), 7.0);
}

}  // namespace
