// Several rows at once (contacts in a law, particles in the integrator):
// a register of doubles with the arithmetic a kernel needs, and the same
// interface on one plain double, so a kernel is written once as a template
// and runs W::width rows at a time with a one-row tail. Widths: S (one
// double), P2 (SSE2, two), P4 (AVX2, four), P8 (AVX-512, eight); W is the
// widest this build targets (GOUGE_SIMD in CMakeLists.txt). Every operation
// is the IEEE operation of the scalar code, lane by lane (add, mul, div and
// sqrt are correctly rounded in every width, and the build forbids fusing a
// multiply and an add: -ffp-contract=off), so every width gives the same
// bits, and a result does not depend on which width a row fell in
// (tests/test_lanes.cpp).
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
#if defined(__AVX2__) || defined(__AVX512F__)
#include <immintrin.h>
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
  // One-byte flags (a contact's real, sliding): small integers only.
  static V load_i8(const std::int8_t* p) { return static_cast<double>(*p); }
  static void store_i8(std::int8_t* p, V v) { *p = static_cast<std::int8_t>(v); }
  static void store_mask(double* p, M m) { *p = m ? 1.0 : 0.0; }
  static M load_mask(const double* p) { return *p != 0.0; }
  static V set(double x) { return x; }
  static V gather(const double* base, const std::int32_t* idx) { return base[idx[0]]; }
  // Row l's record of four, out[4l .. 4l + 3] = (a, b, c, d) of lane l.
  static void store_rows4(double* out, V a, V b, V c, V d) { out[0] = a, out[1] = b, out[2] = c, out[3] = d; }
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
  static bool any(M m) { return m; }
  static void scatter(double* base, const std::int32_t* idx, V v) { base[idx[0]] = v; }
  // base[idx] where m is set, +0.0 elsewhere (masked lanes are not read).
  static V gather_m(const double* base, const std::int32_t* idx, M m) { return m ? base[idx[0]] : 0.0; }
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
  static V load_i8(const std::int8_t* p) { return _mm_set_pd(static_cast<double>(p[1]), static_cast<double>(p[0])); }
  static void store_i8(std::int8_t* p, V v) {
    const __m128i i = _mm_cvttpd_epi32(v.v);
    p[0] = static_cast<std::int8_t>(_mm_cvtsi128_si32(i));
    p[1] = static_cast<std::int8_t>(_mm_cvtsi128_si32(_mm_srli_si128(i, 4)));
  }
  static V set(double x) { return _mm_set1_pd(x); }
  // A mask kept in memory as its bit pattern (all ones or all zeros per
  // lane); read back, any nonzero lane is set (S's 1.0 too).
  static void store_mask(double* p, M m) { _mm_storeu_pd(p, m.m); }
  static M load_mask(const double* p) { return {_mm_cmpneq_pd(_mm_loadu_pd(p), _mm_setzero_pd())}; }
  static V gather(const double* base, const std::int32_t* idx) { return _mm_set_pd(base[idx[1]], base[idx[0]]); }
  static void store_rows4(double* out, V a, V b, V c, V d) {
    _mm_storeu_pd(out, _mm_unpacklo_pd(a.v, b.v));
    _mm_storeu_pd(out + 2, _mm_unpacklo_pd(c.v, d.v));
    _mm_storeu_pd(out + 4, _mm_unpackhi_pd(a.v, b.v));
    _mm_storeu_pd(out + 6, _mm_unpackhi_pd(c.v, d.v));
  }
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
  static bool any(M m) { return _mm_movemask_pd(m.m) != 0; }
  static void scatter(double* base, const std::int32_t* idx, V v) {
    _mm_storel_pd(base + idx[0], v.v);
    _mm_storeh_pd(base + idx[1], v.v);
  }
  static V gather_m(const double* base, const std::int32_t* idx, M m) {
    const int bits = _mm_movemask_pd(m.m);
    return _mm_set_pd(bits & 2 ? base[idx[1]] : 0.0, bits & 1 ? base[idx[0]] : 0.0);
  }
};
#else
using P2 = S;  // no SSE2: one row at a time, same results
#endif

#if defined(__AVX2__)
// ---- four lanes: AVX2 -------------------------------------------------------
struct P4 {
  struct V {
    __m256d v;
    V() = default;
    V(__m256d x) : v(x) {}  // NOLINT: implicit by design
    V(double x) : v(_mm256_set1_pd(x)) {}  // NOLINT
    friend V operator+(V a, V b) { return _mm256_add_pd(a.v, b.v); }
    friend V operator-(V a, V b) { return _mm256_sub_pd(a.v, b.v); }
    friend V operator*(V a, V b) { return _mm256_mul_pd(a.v, b.v); }
    friend V operator/(V a, V b) { return _mm256_div_pd(a.v, b.v); }
    friend V operator-(V a) { return _mm256_xor_pd(a.v, _mm256_set1_pd(-0.0)); }
    V& operator+=(V b) { return *this = *this + b; }
    V& operator-=(V b) { return *this = *this - b; }
    V& operator*=(V b) { return *this = *this * b; }
  };
  struct M {
    __m256d m;
  };
  static constexpr int width = 4;
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, V v) { _mm256_storeu_pd(p, v.v); }
  static V load_i32(const std::int32_t* p) {
    return _mm256_cvtepi32_pd(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
  }
  static void store_i32(std::int32_t* p, V v) {
    _mm_storeu_si128(reinterpret_cast<__m128i*>(p), _mm256_cvttpd_epi32(v.v));
  }
  static V load_i8(const std::int8_t* p) {
    std::int32_t four;
    std::memcpy(&four, p, sizeof four);
    return _mm256_cvtepi32_pd(_mm_cvtepi8_epi32(_mm_cvtsi32_si128(four)));
  }
  static void store_i8(std::int8_t* p, V v) {  // saturating packs: exact for the flags' -1, 0, 1
    const __m128i w = _mm_packs_epi32(_mm256_cvttpd_epi32(v.v), _mm_setzero_si128());
    const std::int32_t four = _mm_cvtsi128_si32(_mm_packs_epi16(w, _mm_setzero_si128()));
    std::memcpy(p, &four, sizeof four);
  }
  static V set(double x) { return _mm256_set1_pd(x); }
  static void store_mask(double* p, M m) { _mm256_storeu_pd(p, m.m); }
  static M load_mask(const double* p) { return {_mm256_cmp_pd(_mm256_loadu_pd(p), _mm256_setzero_pd(), _CMP_NEQ_UQ)}; }
  // Gathers as four scalar loads, not vgatherdpd: on the AMD EPYC (Zen 3)
  // machine the hardware gathers made the contact law 1.14x slower at 1e3
  // disks and 1.19x at 1e4 (interleaved A/B, same bits; docs/performance.md).
  // Build with -DGOUGE_P4_HARDWARE_GATHER to A/B the instruction on another
  // CPU (an Intel one was not measured).
  static V gather(const double* base, const std::int32_t* idx) {
#if defined(GOUGE_P4_HARDWARE_GATHER)
    // The masked form with every lane set: GCC 12's unmasked one warns of an
    // uninitialized variable of its own (GCC bug 105593).
    const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
    return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(idx)), all, 8);
#else
    return load4(base, idx[0], idx[1], idx[2], idx[3]);
#endif
  }
  // A 4x4 transpose: four 256-bit stores, one per row.
  static void store_rows4(double* out, V a, V b, V c, V d) { transpose_store(out, a.v, b.v, c.v, d.v); }
  static void transpose_store(double* out, __m256d a, __m256d b, __m256d c, __m256d d) {
    const __m256d ab02 = _mm256_unpacklo_pd(a, b), ab13 = _mm256_unpackhi_pd(a, b);  // a0 b0 a2 b2, a1 b1 a3 b3
    const __m256d cd02 = _mm256_unpacklo_pd(c, d), cd13 = _mm256_unpackhi_pd(c, d);
    _mm256_storeu_pd(out, _mm256_permute2f128_pd(ab02, cd02, 0x20));
    _mm256_storeu_pd(out + 4, _mm256_permute2f128_pd(ab13, cd13, 0x20));
    _mm256_storeu_pd(out + 8, _mm256_permute2f128_pd(ab02, cd02, 0x31));
    _mm256_storeu_pd(out + 12, _mm256_permute2f128_pd(ab13, cd13, 0x31));
  }
  template <class F>
  static void for_lanes(V& v, F&& f) { v = _mm256_set_pd(f(3), f(2), f(1), f(0)); }
  static V sqrt(V x) { return _mm256_sqrt_pd(x.v); }
  static V select(M m, V a, V b) { return _mm256_blendv_pd(b.v, a.v, m.m); }
  static M select_m(M m, M a, M b) { return {_mm256_blendv_pd(b.m, a.m, m.m)}; }
  static M and_(M a, M b) { return {_mm256_and_pd(a.m, b.m)}; }
  static M or_(M a, M b) { return {_mm256_or_pd(a.m, b.m)}; }
  static M not_(M a) { return {_mm256_xor_pd(a.m, _mm256_castsi256_pd(_mm256_set1_epi32(-1)))}; }
  static M gt(V a, V b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)}; }
  static M ge(V a, V b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)}; }
  static M lt(V a, V b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)}; }
  static M ne(V a, V b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)}; }
  static bool any(M m) { return _mm256_movemask_pd(m.m) != 0; }
  static void scatter(double* base, const std::int32_t* idx, V v) {
    alignas(32) double t[4];
    _mm256_store_pd(t, v.v);
    for (int l = 0; l < 4; ++l) base[idx[l]] = t[l];
  }
  // A lane whose mask is clear reads nothing of its own index (it may be out
  // of range) and gives +0.0; without branches on the mask, which is data
  // (a run's end): such a lane loads the first set lane's entry instead.
  static V gather_m(const double* base, const std::int32_t* idx, M m) {
#if defined(GOUGE_P4_HARDWARE_GATHER)
    return _mm256_mask_i32gather_pd(_mm256_setzero_pd(), base, _mm_loadu_si128(reinterpret_cast<const __m128i*>(idx)), m.m, 8);
#else
    const int bits = _mm256_movemask_pd(m.m);
    if (bits == 0) return _mm256_setzero_pd();
    const std::int32_t safe = idx[__builtin_ctz(static_cast<unsigned>(bits))];
    const V v = load4(base, bits & 1 ? idx[0] : safe, bits & 2 ? idx[1] : safe, bits & 4 ? idx[2] : safe,
                      bits & 8 ? idx[3] : safe);
    return _mm256_and_pd(v.v, m.m);
#endif
  }

  // Four scalar loads into one register (P8's gathers take two).
  static V load4(const double* base, std::int32_t i0, std::int32_t i1, std::int32_t i2, std::int32_t i3) {
    const __m128d lo = _mm_loadh_pd(_mm_load_sd(base + i0), base + i1);
    const __m128d hi = _mm_loadh_pd(_mm_load_sd(base + i2), base + i3);
    return _mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1);
  }
};
#endif

#if defined(__AVX512F__)
// ---- eight lanes: AVX-512 ---------------------------------------------------
// Masks are the k registers; store_mask writes a lane's mask as all ones or
// all zeros (P2's and P4's form), load_mask takes any nonzero lane as set.
struct P8 {
  struct V {
    __m512d v;
    V() = default;
    V(__m512d x) : v(x) {}  // NOLINT: implicit by design
    V(double x) : v(_mm512_set1_pd(x)) {}  // NOLINT
    friend V operator+(V a, V b) { return _mm512_add_pd(a.v, b.v); }
    friend V operator-(V a, V b) { return _mm512_sub_pd(a.v, b.v); }
    friend V operator*(V a, V b) { return _mm512_mul_pd(a.v, b.v); }
    friend V operator/(V a, V b) { return _mm512_div_pd(a.v, b.v); }
    friend V operator-(V a) {
      return _mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), _mm512_set1_epi64(INT64_MIN)));
    }
    V& operator+=(V b) { return *this = *this + b; }
    V& operator-=(V b) { return *this = *this - b; }
    V& operator*=(V b) { return *this = *this * b; }
  };
  struct M {
    __mmask8 m;
  };
  static constexpr int width = 8;
  // The masked forms with every lane set: GCC 12's unmasked intrinsics warn
  // of an uninitialized variable of their own (GCC bug 105593).
  static constexpr __mmask8 kAll = 0xFF;
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, V v) { _mm512_storeu_pd(p, v.v); }
  static V load_i32(const std::int32_t* p) {
    return _mm512_mask_cvtepi32_pd(_mm512_setzero_pd(), kAll, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
  }
  static void store_i32(std::int32_t* p, V v) {
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), _mm512_mask_cvttpd_epi32(_mm256_setzero_si256(), kAll, v.v));
  }
  static V load_i8(const std::int8_t* p) {
    std::int64_t eight;
    std::memcpy(&eight, p, sizeof eight);
    return _mm512_mask_cvtepi32_pd(_mm512_setzero_pd(), kAll, _mm256_cvtepi8_epi32(_mm_cvtsi64_si128(eight)));
  }
  static void store_i8(std::int8_t* p, V v) {  // saturating packs: exact for the flags' -1, 0, 1
    const __m256i i = _mm512_mask_cvttpd_epi32(_mm256_setzero_si256(), kAll, v.v);
    const __m128i w = _mm_packs_epi32(_mm256_castsi256_si128(i), _mm256_extracti128_si256(i, 1));
    const std::int64_t eight = _mm_cvtsi128_si64(_mm_packs_epi16(w, _mm_setzero_si128()));
    std::memcpy(p, &eight, sizeof eight);
  }
  static V set(double x) { return _mm512_set1_pd(x); }
  static void store_mask(double* p, M m) {
    _mm512_storeu_si512(p, _mm512_maskz_mov_epi64(m.m, _mm512_set1_epi64(-1)));
  }
  static M load_mask(const double* p) {
    const __m512i b = _mm512_loadu_si512(p);
    return {_mm512_test_epi64_mask(b, b)};
  }
  // Gathers as eight scalar loads, as P4's: on the AMD EPYC Zen 5 machine
  // vgatherdpd made the step 1.16x slower at 1e3 disks, 1.17x at 1e4 and
  // 1.03x at 1e6 (interleaved A/B, same bits; docs/performance.md, eleventh
  // session). Build with -DGOUGE_P8_HARDWARE_GATHER for the instruction (the
  // Intel machine of the first sessions was not measured either way).
  // Always inlined: GCC 12 otherwise calls it from the law's loops, and
  // inlined the step was 0.91x again at 1e4.
  __attribute__((always_inline)) static V gather(const double* base, const std::int32_t* idx) {
#if defined(GOUGE_P8_HARDWARE_GATHER)
    return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), kAll, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx)), base, 8);
#else
    // Both halves through the masked insert (its unmasked form and the
    // zero-extending cast warn: GCC bug 105593, as kAll says).
    const __m512d zero = _mm512_setzero_pd();
    const __m512d lo = _mm512_mask_insertf64x4(zero, kAll, zero, P4::load4(base, idx[0], idx[1], idx[2], idx[3]).v, 0);
    return _mm512_mask_insertf64x4(zero, kAll, lo, P4::load4(base, idx[4], idx[5], idx[6], idx[7]).v, 1);
#endif
  }
  // Two 4x4 transposes of the halves (AVX-512 has AVX2's shuffles), each
  // half through the masked extract (GCC 12's cast and unmasked extract warn
  // of an uninitialized variable of their own: bug 105593, as kAll says).
  // Always inlined: with the law's loop instantiated for the thread team's
  // run() as well as the serial one, GCC 12 called it (2.6 % of a
  // one-thread step at 1e3 disks, the law 1.11x slower).
  __attribute__((always_inline)) static void store_rows4(double* out, V a, V b, V c, V d) {
    P4::transpose_store(out, half<0>(a.v), half<0>(b.v), half<0>(c.v), half<0>(d.v));
    P4::transpose_store(out + 16, half<1>(a.v), half<1>(b.v), half<1>(c.v), half<1>(d.v));
  }
  template <int H>
  static __m256d half(__m512d v) { return _mm512_mask_extractf64x4_pd(_mm256_setzero_pd(), 0xF, v, H); }
  template <class F>
  static void for_lanes(V& v, F&& f) { v = _mm512_set_pd(f(7), f(6), f(5), f(4), f(3), f(2), f(1), f(0)); }
  static V sqrt(V x) { return _mm512_mask_sqrt_pd(_mm512_setzero_pd(), kAll, x.v); }
  static V select(M m, V a, V b) { return _mm512_mask_blend_pd(m.m, b.v, a.v); }
  static M select_m(M m, M a, M b) { return {static_cast<__mmask8>((m.m & a.m) | (~m.m & b.m))}; }
  static M and_(M a, M b) { return {static_cast<__mmask8>(a.m & b.m)}; }
  static M or_(M a, M b) { return {static_cast<__mmask8>(a.m | b.m)}; }
  static M not_(M a) { return {static_cast<__mmask8>(~a.m)}; }
  static M gt(V a, V b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GT_OQ)}; }
  static M ge(V a, V b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_GE_OQ)}; }
  static M lt(V a, V b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_LT_OQ)}; }
  static M ne(V a, V b) { return {_mm512_cmp_pd_mask(a.v, b.v, _CMP_NEQ_UQ)}; }
  static bool any(M m) { return m.m != 0; }
  // Lanes with equal indices: the highest lane's value is stored.
  static void scatter(double* base, const std::int32_t* idx, V v) {
    _mm512_i32scatter_pd(base, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx)), v.v, 8);
  }
  static V gather_m(const double* base, const std::int32_t* idx, M m) {
    return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m.m, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(idx)), base, 8);
  }
};
#endif

// The widest form this build targets: what the kernels' main loops use.
#if defined(__AVX512F__)
using W = P8;
#elif defined(__AVX2__)
using W = P4;
#else
using W = P2;
#endif

}  // namespace gouge::lanes
