// Two rows at once (two contacts in a law, two particles in the
// integrator): a pair of doubles (an SSE2 register on x86-64) with the
// arithmetic a kernel needs, and the same interface on one plain double, so
// a kernel is written once as a template and runs two rows at a time with a
// one-row tail. Every operation is the IEEE operation of the scalar
// code, lane by lane (SSE2's add, mul, div and sqrt are correctly rounded as
// the scalar ones are): the two forms give the same bits.
//
// Why by hand: GCC 12 will not if-convert a contact law this size (its jump
// threading duplicates the paths first), so the straight-line loop stays
// scalar; these types make the vector form explicit. Users:
// plugins/cundall_strack/cundall_strack.cpp, plugins/integrator/newton.cpp.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace gouge::lanes {

// ---- one lane: plain double and bool ----------------------------------------
struct S {
  using V = double;
  using M = bool;
  static constexpr int width = 1;
  static V load(const double* p) { return *p; }
  static void store(double* p, V v) { *p = v; }
  static V load_i32(const std::int32_t* p) { return static_cast<double>(*p); }
  static void store_i32(std::int32_t* p, V v) { *p = static_cast<std::int32_t>(v); }
  static void store_mask(double* p, M m) { *p = m ? 1.0 : 0.0; }
  static M load_mask(const double* p) { return *p != 0.0; }
  static V set(double x) { return x; }
  static V gather(const double* base, const std::int32_t* idx) { return base[idx[0]]; }
  template <class F>
  static void for_lanes(V& v, F&& f) { v = f(0); }
  static V sqrt(V x) { return __builtin_sqrt(x); }
  static V select(M m, V a, V b) { return m ? a : b; }
  static M select_m(M m, M a, M b) { return m ? a : b; }
  static M and_(M a, M b) { return a && b; }
  static M or_(M a, M b) { return a || b; }
  static M not_(M a) { return !a; }
  static M gt(V a, V b) { return a > b; }
  static M ge(V a, V b) { return a >= b; }
  static M lt(V a, V b) { return a < b; }
  static M ne(V a, V b) { return a != b; }
};

#if defined(__SSE2__)
// ---- two lanes: SSE2 --------------------------------------------------------
struct P2 {
  struct V {
    __m128d v;
    V() = default;
    V(__m128d x) : v(x) {}  // NOLINT: implicit by design
    V(double x) : v(_mm_set1_pd(x)) {}  // NOLINT
    friend V operator+(V a, V b) { return _mm_add_pd(a.v, b.v); }
    friend V operator-(V a, V b) { return _mm_sub_pd(a.v, b.v); }
    friend V operator*(V a, V b) { return _mm_mul_pd(a.v, b.v); }
    friend V operator/(V a, V b) { return _mm_div_pd(a.v, b.v); }
    friend V operator-(V a) { return _mm_xor_pd(a.v, _mm_set1_pd(-0.0)); }
    V& operator+=(V b) { return *this = *this + b; }
    V& operator-=(V b) { return *this = *this - b; }
    V& operator*=(V b) { return *this = *this * b; }
  };
  struct M {
    __m128d m;
  };
  static constexpr int width = 2;
  static V load(const double* p) { return _mm_loadu_pd(p); }
  static void store(double* p, V v) { _mm_storeu_pd(p, v.v); }
  static V load_i32(const std::int32_t* p) {
    std::int64_t two;
    std::memcpy(&two, p, sizeof two);
    return _mm_cvtepi32_pd(_mm_cvtsi64_si128(two));
  }
  static void store_i32(std::int32_t* p, V v) {
    const std::int64_t two = _mm_cvtsi128_si64(_mm_cvttpd_epi32(v.v));
    std::memcpy(p, &two, sizeof two);
  }
  static V set(double x) { return _mm_set1_pd(x); }
  // A mask kept in memory as its bit pattern (all ones or all zeros per lane).
  static void store_mask(double* p, M m) { _mm_storeu_pd(p, m.m); }
  static M load_mask(const double* p) { return {_mm_loadu_pd(p)}; }
  static V gather(const double* base, const std::int32_t* idx) { return _mm_set_pd(base[idx[1]], base[idx[0]]); }
  template <class F>
  static void for_lanes(V& v, F&& f) { v = _mm_set_pd(f(1), f(0)); }
  static V sqrt(V x) { return _mm_sqrt_pd(x.v); }
  static V select(M m, V a, V b) { return _mm_or_pd(_mm_and_pd(m.m, a.v), _mm_andnot_pd(m.m, b.v)); }
  static M select_m(M m, M a, M b) { return {_mm_or_pd(_mm_and_pd(m.m, a.m), _mm_andnot_pd(m.m, b.m))}; }
  static M and_(M a, M b) { return {_mm_and_pd(a.m, b.m)}; }
  static M or_(M a, M b) { return {_mm_or_pd(a.m, b.m)}; }
  static M not_(M a) { return {_mm_xor_pd(a.m, _mm_castsi128_pd(_mm_set1_epi32(-1)))}; }
  static M gt(V a, V b) { return {_mm_cmpgt_pd(a.v, b.v)}; }
  static M ge(V a, V b) { return {_mm_cmpge_pd(a.v, b.v)}; }
  static M lt(V a, V b) { return {_mm_cmplt_pd(a.v, b.v)}; }
  static M ne(V a, V b) { return {_mm_cmpneq_pd(a.v, b.v)}; }
};
#else
using P2 = S;  // no SSE2: one row at a time, same results
#endif

}  // namespace gouge::lanes
