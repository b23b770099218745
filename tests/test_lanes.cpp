// The multi-lane arithmetic of core/include/gouge/lanes.hpp (P2, and P4 and
// P8 where the build targets AVX2 or AVX-512) against the one-lane (plain
// double) form, bit for bit: the batched contact law relies on a contact
// giving the same bits whether it falls in a wide step or in a batch's last
// rows, and a run on the same bits whatever the build's SIMD width.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "gouge/lanes.hpp"

namespace {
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

template <class L>
double lane(typename L::V v, int l) {
  double out[L::width];
  L::store(out, v);
  return out[l];
}

template <class L>
class Lanes : public ::testing::Test {};
using Widths = ::testing::Types<gouge::lanes::P2
#if defined(__AVX2__)
                                ,
                                gouge::lanes::P4
#endif
#if defined(__AVX512F__)
                                ,
                                gouge::lanes::P8
#endif
                                >;
TYPED_TEST_SUITE(Lanes, Widths);

TEST(LanesBuild, TheWidestFormIsTheOneTheBuildTargets) {
#if defined(__AVX512F__)
  EXPECT_EQ(gouge::lanes::W::width, 8);
#elif defined(__AVX2__)
  EXPECT_EQ(gouge::lanes::W::width, 4);
#else
  EXPECT_EQ(gouge::lanes::W::width, 2);
#endif
}

TYPED_TEST(Lanes, ArithmeticHasTheScalarBits) {
  using P2 = TypeParam;
  constexpr int w = P2::width;
  const std::vector<double> v = samples();
  const std::size_t n = v.size() - 2 * w;
  for (std::size_t i = 0; i < n; i += w) {
    double a[w], b[w];
    for (int l = 0; l < w; ++l) a[l] = v[i + l], b[l] = v[i + w + l];
    const typename P2::V A = P2::load(a), B = P2::load(b);
    const typename P2::V sum = A + B, diff = A - B, prod = A * B, quot = A / B, neg = -A;
    const typename P2::V root = P2::sqrt(typename P2::V(std::fabs(a[0])) * A * A);  // non-negative arguments
    const typename P2::V sel = P2::select(P2::gt(A, B), A, B), sel_ge = P2::select(P2::ge(A, B), A, B);
    const typename P2::V sel_lt = P2::select(P2::lt(A, B), A, B), sel_ne = P2::select(P2::ne(A, B), A, B);
    for (int l = 0; l < w; ++l) {
      const double x = a[l], y = b[l];
      EXPECT_EQ(bits(lane<P2>(sum, l)), bits(x + y));
      EXPECT_EQ(bits(lane<P2>(diff, l)), bits(x - y));
      EXPECT_EQ(bits(lane<P2>(prod, l)), bits(x * y));
      EXPECT_EQ(bits(lane<P2>(quot, l)), bits(x / y));
      EXPECT_EQ(bits(lane<P2>(neg, l)), bits(-x));
      EXPECT_EQ(bits(lane<P2>(root, l)), bits(S::sqrt(std::fabs(a[0]) * x * x)));
      EXPECT_EQ(bits(lane<P2>(sel, l)), bits(S::select(S::gt(x, y), x, y)));
      EXPECT_EQ(bits(lane<P2>(sel_ge, l)), bits(S::select(S::ge(x, y), x, y)));
      EXPECT_EQ(bits(lane<P2>(sel_lt, l)), bits(S::select(S::lt(x, y), x, y)));
      EXPECT_EQ(bits(lane<P2>(sel_ne, l)), bits(S::select(S::ne(x, y), x, y)));
    }
  }
}

TYPED_TEST(Lanes, MasksCombineAsBooleans) {
  using P2 = TypeParam;
  constexpr int w = P2::width;
  double a[w], b[w];
  for (int l = 0; l < w; ++l) a[l] = l % 2 ? -1.0 : 1.0, b[l] = 0.0;
  const typename P2::V A = P2::load(a), B = P2::load(b), one = P2::set(1.0), zero = P2::set(0.0);
  const typename P2::M pos = P2::gt(A, B), neg = P2::lt(A, B);
  auto as_double = [&](typename P2::M m, int l) { return lane<P2>(P2::select(m, one, zero), l); };
  EXPECT_EQ(as_double(pos, 0), 1.0);
  EXPECT_EQ(as_double(pos, 1), 0.0);
  EXPECT_EQ(as_double(P2::not_(pos), 0), 0.0);
  EXPECT_EQ(as_double(P2::not_(pos), 1), 1.0);
  EXPECT_EQ(as_double(P2::and_(pos, neg), 0), 0.0);
  EXPECT_EQ(as_double(P2::or_(pos, neg), 1), 1.0);
  EXPECT_EQ(as_double(P2::select_m(pos, neg, pos), 0), 0.0);  // lane 0: pos is set, takes neg (0)
  EXPECT_EQ(as_double(P2::select_m(pos, neg, pos), 1), 0.0);  // lane 1: takes pos (0)
  // A mask through memory, as the law's two stages pass it; and S's 1.0 reads as set.
  double stored[w], ones[w];
  P2::store_mask(stored, pos);
  for (int l = 0; l < w; ++l) {
    EXPECT_EQ(as_double(P2::load_mask(stored), l), l % 2 ? 0.0 : 1.0);
    S::store_mask(ones + l, l % 2 == 0);
  }
  for (int l = 0; l < w; ++l) EXPECT_EQ(as_double(P2::load_mask(ones), l), l % 2 ? 0.0 : 1.0);
  for (int l = 0; l < w; ++l) EXPECT_EQ(S::load_mask(stored + l), l % 2 == 0);
}

TYPED_TEST(Lanes, GatherAndIntegerColumnsRoundTrip) {
  using P2 = TypeParam;
  constexpr int w = P2::width;
  double base[2 * w];
  std::int32_t idx[w], flags[w + 1], out[w + 2];
  for (int l = 0; l < 2 * w; ++l) base[l] = 10.0 + l;
  for (int l = 0; l < w; ++l) idx[l] = (3 * l + 1) % (2 * w), flags[l] = l - 1;
  flags[w] = 7;
  const typename P2::V g = P2::gather(base, idx);
  for (int l = 0; l < w; ++l) EXPECT_EQ(lane<P2>(g, l), 10.0 + idx[l]);
  for (int l = 0; l < w + 2; ++l) out[l] = 5;
  P2::store_i32(out + 1, P2::load_i32(flags));  // writes w ints, no more
  EXPECT_EQ(out[0], 5);
  for (int l = 0; l < w; ++l) EXPECT_EQ(out[1 + l], l - 1);
  EXPECT_EQ(out[w + 1], 5);
  EXPECT_EQ(S::load_i32(flags + w), 7.0);
  // The one-byte flags (a contact's real: -1, 0, 1; sliding: 0, 1): each
  // lane's value, w bytes written and no more.
  std::int8_t b[w + 1], bout[w + 2];
  for (int l = 0; l < w; ++l) b[l] = static_cast<std::int8_t>(l % 3 - 1);
  b[w] = 9;
  const typename P2::V bv = P2::load_i8(b);
  for (int l = 0; l < w; ++l) EXPECT_EQ(lane<P2>(bv, l), static_cast<double>(l % 3 - 1)) << "lane " << l;
  for (int l = 0; l < w + 2; ++l) bout[l] = 5;
  P2::store_i8(bout + 1, bv);
  EXPECT_EQ(bout[0], 5);
  for (int l = 0; l < w; ++l) EXPECT_EQ(bout[1 + l], l % 3 - 1) << "lane " << l;
  EXPECT_EQ(bout[w + 1], 5);
  typename P2::V f;
  P2::for_lanes(f, [&](int l) { return 0.5 * l; });
  for (int l = 0; l < w; ++l) EXPECT_EQ(lane<P2>(f, l), 0.5 * l);
}

}  // namespace

namespace {
using gouge::lanes::S;

// store_rows4 writes lane l's four values as row l's record, out[4l .. 4l + 3],
// and nothing past the last row; S's form is the same per row.
TYPED_TEST(Lanes, StoreRows4WritesOneRecordPerLane) {
  using L = TypeParam;
  constexpr int w = L::width;
  typename L::V v[4];
  for (int j = 0; j < 4; ++j) L::for_lanes(v[j], [&](int l) { return 100.0 * l + j; });
  double out[4 * w + 1];
  out[4 * w] = -1.0;
  L::store_rows4(out, v[0], v[1], v[2], v[3]);
  for (int l = 0; l < w; ++l)
    for (int j = 0; j < 4; ++j) EXPECT_EQ(out[4 * l + j], 100.0 * l + j) << "row " << l << " field " << j;
  EXPECT_EQ(out[4 * w], -1.0);
  double one[4];
  S::store_rows4(one, 1.0, 2.0, 3.0, 4.0);
  EXPECT_EQ(one[0] + 10 * one[1] + 100 * one[2] + 1000 * one[3], 4321.0);
}

TYPED_TEST(Lanes, AnyScatterAndMaskedGather) {
  using L = TypeParam;
  constexpr int w = L::width;
  double a[w], base[2 * w + 1], out[2 * w + 1];
  std::int32_t idx[w];
  for (int l = 0; l < w; ++l) a[l] = l == w - 1 ? 1.0 : -1.0, idx[l] = 2 * l + 1;
  for (int l = 0; l < 2 * w + 1; ++l) base[l] = 100.0 + l, out[l] = -7.0;
  const typename L::V A = L::load(a), zero = L::set(0.0);
  EXPECT_TRUE(L::any(L::gt(A, zero)));       // only the last lane
  EXPECT_FALSE(L::any(L::gt(A, L::set(2.0))));
  // Scatter writes exactly the indexed slots.
  L::scatter(out, idx, A);
  for (int l = 0; l < 2 * w + 1; ++l) EXPECT_EQ(out[l], l % 2 == 1 ? a[(l - 1) / 2] : -7.0);
  // A masked gather reads the set lanes and gives +0.0 in the others
  // (whose slot holds a nonzero value).
  const typename L::M m = L::lt(A, zero);  // every lane but the last
  std::int32_t far[w];
  for (int l = 0; l < w; ++l) far[l] = l == w - 1 ? 2 * w : idx[l];
  const typename L::V g = L::gather_m(base, far, m);
  for (int l = 0; l < w; ++l) {
    const double got = lane<L>(g, l);
    if (l == w - 1) {
      EXPECT_EQ(bits(got), bits(0.0));
    } else {
      EXPECT_EQ(got, base[idx[l]]);
    }
  }
  EXPECT_EQ(S::gather_m(base, idx, false), 0.0);
  EXPECT_EQ(S::gather_m(base, idx, true), base[idx[0]]);
}

// A clear lane's index is never read: the reduction's runs end at different
// entries, and past a run's end the index may point beyond the array (here
// 2^28 doubles past it: a read would fault). With the first lane clear, and
// with every lane clear.
TYPED_TEST(Lanes, AMaskedGatherReadsNoClearLanesIndex) {
  using L = TypeParam;
  constexpr int w = L::width;
  volatile std::int32_t far = std::int32_t{1} << 28;  // volatile: no constant for the compiler to check
  double base[w], first_clear[w], none[w];
  std::int32_t idx[w], wild[w];
  for (int l = 0; l < w; ++l) {
    base[l] = 10.0 + l;
    idx[l] = w - 1 - l;
    wild[l] = far;
    first_clear[l] = l == 0 ? 0.0 : 1.0;
    none[l] = 0.0;
  }
  typename L::M m = L::load_mask(first_clear);
  for (int l = 1; l < w; ++l) wild[l] = idx[l];
  const typename L::V g = L::gather_m(base, wild, m);
  EXPECT_EQ(bits(lane<L>(g, 0)), bits(0.0));
  for (int l = 1; l < w; ++l) EXPECT_EQ(lane<L>(g, l), base[idx[l]]);
  for (int l = 0; l < w; ++l) wild[l] = far;
  m = L::load_mask(none);
  const typename L::V z = L::gather_m(base, wild, m);
  for (int l = 0; l < w; ++l) EXPECT_EQ(bits(lane<L>(z, l)), bits(0.0));
}

}  // namespace
