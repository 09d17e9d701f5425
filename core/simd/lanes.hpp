#pragma once
// Lanes: kLanes doubles advanced together, one closed-loop scenario per
// lane. The one header of the project that touches the vector
// unit: everything else is written once as a template over the value type
// T, instantiated with T = double (the scalar path) and T = Vec (lanes).
//
// Vec is a GCC/Clang vector extension (portable C++ operators; the only
// intrinsics are any()'s vptest with AVX2 and trunc()'s vroundpd / vrndscalepd
// with AVX2 or AVX-512): it is one register with 4 lanes and -mavx2, 8 and
// -mavx512f (CMake RAISC_SIMD, the lane kernels only) or 2 and SSE2 alone
// (CMake's default without AVX2); a wider Vec than the registers (set by
// hand) is split by the compiler into halves.
//
// Bit-identity of the two paths: + - * / and sqrt are IEEE-rounded the same
// in a vector lane and in a scalar register, the build has
// -ffp-contract=off (no fused multiply-add anywhere), and the only
// transcendental functions, exp, log and tanh below, are the same sequence of
// those operations for both types. So a lane reproduces the scalar run of
// its scenario bit for bit (tests/lane_simulator_test.cpp).
//
// exp and log: Cephes' rational approximations (S. L. Moshier, Cephes Math
// Library, exp.c and log.c), within 1 ulp of the correctly rounded value on
// their range (tested against the C library to <= 2 ulp); normal results only
// (exp's argument below -708 gives 0, above 709.78 +inf; log's subnormal inputs are scaled first), NaN propagates.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#if defined(__AVX2__)
#include <immintrin.h>
#endif

#ifndef RAISC_LANES
#define RAISC_LANES 4
#endif
#ifndef RAISC_GROUP_VECTORS  // CMakeLists.txt: 3 with 2 or 4 lanes, 2 with 8
#define RAISC_GROUP_VECTORS 2
#endif

// Vec passed by value has a different ABI with and without AVX: the lane
// kernels are compiled with the lane flags only (CMake RAISC_SIMD), and a
// translation unit without them must not instantiate a Vec function.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"

/// The lane kernels are small functions called per step: always inlined,
/// so that vectors stay in registers (the call ABI passes them in memory).
#define RAISC_KERNEL [[gnu::always_inline]] inline

namespace raisc::simd {

inline constexpr int kLanes = RAISC_LANES;
static_assert(kLanes == 2 || kLanes == 4 || kLanes == 8, "RAISC_LANES must be 2, 4 or 8");

using Vec = double __attribute__((vector_size(8 * kLanes)));
/// Two doubles, the baseline instruction set's own width (SSE2): for a small
/// kernel of the scalar path (the Kalman filter's step) in a build whose
/// other code is scalar: on processors that lower their clock for 512-bit
/// work, a frequent 512-bit multiply slows the whole loop
/// (build/bench_vector_clock; figures in docs/tuning.md).
using Vec2 = double __attribute__((vector_size(16)));
using IVec = std::int64_t __attribute__((vector_size(8 * kLanes)));  ///< also a lane mask: -1 true, 0 false
using UVec = std::uint64_t __attribute__((vector_size(8 * kLanes)));  ///< 64-bit words mod 2^64 (random streams)

// ---- the operations both types share -------------------------------------

RAISC_KERNEL double broadcast(double x, double) { return x; }
RAISC_KERNEL Vec broadcast(double x, Vec) { return Vec{} + x; }

/// cond ? a : b, lane by lane.
RAISC_KERNEL double select(bool m, double a, double b) { return m ? a : b; }
RAISC_KERNEL Vec select(IVec m, Vec a, Vec b) { return m ? a : b; }

RAISC_KERNEL double abs(double x) { return std::fabs(x); }
RAISC_KERNEL Vec abs(Vec x) { return (Vec)((IVec)x & ~(IVec{} + INT64_MIN)); }

/// std::max's rule, (a < b) ? b : a.
RAISC_KERNEL double max(double a, double b) { return a < b ? b : a; }
RAISC_KERNEL Vec max(Vec a, Vec b) { return a < b ? b : a; }
/// std::min's rule, (b < a) ? b : a.
RAISC_KERNEL double min(double a, double b) { return b < a ? b : a; }
RAISC_KERNEL Vec min(Vec a, Vec b) { return b < a ? b : a; }

/// (x > 0) - (x < 0): 1, -1 or 0 (0 for NaN).
RAISC_KERNEL double sign(double x) { return (x > 0.0) - (x < 0.0); }
RAISC_KERNEL Vec sign(Vec x) {
  const Vec one = Vec{} + 1.0;
  return x > 0.0 ? one : (x < 0.0 ? -one : Vec{});
}

RAISC_KERNEL double sqrt(double x) { return std::sqrt(x); }
RAISC_KERNEL Vec sqrt(Vec x) {
  Vec r;
  for (int i = 0; i < kLanes; ++i) r[i] = std::sqrt(x[i]);  // vsqrtpd with -fno-math-errno
  return r;
}

/// x - x == 0: false for inf and NaN.
RAISC_KERNEL bool finite(double x) { return x - x == 0.0; }
RAISC_KERNEL IVec finite(Vec x) { return x - x == 0.0; }

RAISC_KERNEL bool any(bool m) { return m; }
RAISC_KERNEL bool any(IVec m) {
#if defined(__AVX2__) && RAISC_LANES == 4
  return !_mm256_testz_si256((__m256i)m, (__m256i)m);
#else
  std::int64_t r = 0;
  for (int i = 0; i < kLanes; ++i) r |= m[i];
  return r != 0;
#endif
}

/// table[index[l]] in each lane l (index < the table's length), one load
/// per lane (AVX-512F's gather instruction measured no faster here).
RAISC_KERNEL Vec gather(const double* table, UVec index, Vec) {
  Vec r;
  for (int l = 0; l < kLanes; ++l) r[l] = table[index[l]];
  return r;
}

/// Lane i of a vector (the scalar itself).
RAISC_KERNEL double lane(double x, int) { return x; }
RAISC_KERNEL double lane(Vec x, int i) { return x[i]; }
/// Whether lane i of a mask is set: a comparison's result (a bool, or an
/// int after | of bools, for one lane; a vector of words, whose type GCC
/// and clang name differently, or a pair of them).
template <class M> RAISC_KERNEL bool is_set(const M& m, int i) {
  if constexpr (std::is_arithmetic_v<M>) return m != 0;
  else return m[i] != 0;
}
RAISC_KERNEL bool lane(IVec m, int i) { return m[i] != 0; }

/// Lane i of a vector set to x (the scalar itself: one lane), the others kept.
RAISC_KERNEL void set(double& v, int, double x) { v = x; }
RAISC_KERNEL void set(Vec& v, int i, double x) { v[i] = x; }

// ---- pairs of lane values: 2 or 3 kLanes scenarios as one value -----------
/// A writable lane of a pair: GCC binds a reference to a vector's element,
/// clang does not, so a pair's lane is written through this.
template <class P, class E>
struct LaneRef {
  P* p;
  int i;
  RAISC_KERNEL operator E() const { return static_cast<const P&>(*p)[i]; }
  RAISC_KERNEL LaneRef& operator=(E x) {
    p->set(i, x);
    return *this;
  }
  RAISC_KERNEL LaneRef& operator=(const LaneRef& o) { return *this = static_cast<E>(o); }
};

/// Two lane values advanced as one (a lane group: the lanes of a first,
/// then b's; a and b are vectors, or b is itself a pair, which makes a
/// triple of vectors). Every operation is applied to a
/// and then to b, so the two halves' dependency chains alternate in the
/// instruction stream and the core overlaps their latencies: HOSM-NSTSM's
/// law is a chain of eight dependent exp and log (each ending in a
/// division), which leaves a single vector's execution units mostly idle.
/// Each half runs exactly the operations of a Vec, so a lane's bits do not
/// change. (A 16-double GCC vector does the same arithmetic, but GCC builds
/// its broadcasts through the stack, lane by lane: half the throughput of 8
/// lanes on this project's VM.)
template <class A, class B = A>
struct Pair {
  A a;
  B b;
  static constexpr int kHalf = static_cast<int>(sizeof(A) / sizeof(double));
  using Elem = std::remove_cvref_t<decltype(std::declval<const A&>()[0])>;  ///< double, or a word for masks
  RAISC_KERNEL LaneRef<Pair, Elem> operator[](int i) { return {this, i}; }
  RAISC_KERNEL Elem operator[](int i) const { return i < kHalf ? a[i] : b[i - kHalf]; }
  RAISC_KERNEL void set(int i, Elem x) {
    if (i < kHalf)
      a[i] = x;
    else
      b[i - kHalf] = x;
  }
  RAISC_KERNEL Pair& operator+=(const Pair& o) { return a += o.a, b += o.b, *this; }
  RAISC_KERNEL Pair operator-() const { return {-a, -b}; }
  RAISC_KERNEL Pair operator~() const { return {~a, ~b}; }
};
using PairVec = Pair<Vec>;
inline constexpr int kPairLanes = 2 * kLanes;
/// Three vectors as one value (a vector, then a pair): 3 kLanes scenarios,
/// three chains in turn.
using TripleVec = Pair<Vec, PairVec>;
inline constexpr int kTripleLanes = 3 * kLanes;
/// The vectors of the widest lane group (CMake's RAISC_GROUP_VECTORS, one
/// value for every translation unit): three with 2 or 4 lanes a vector, two
/// with AVX-512's 8, the faster per lane as measured (docs/tuning.md); more
/// vectors overlap more of HOSM-NSTSM's chain of exp and log until the
/// registers run out.
inline constexpr int kGroupVectors = RAISC_GROUP_VECTORS;
static_assert(kGroupVectors == 2 || kGroupVectors == 3, "RAISC_GROUP_VECTORS must be 2 or 3");
inline constexpr int kGroupLanes = kGroupVectors * kLanes;
/// The widest lane group's value type.
using GroupVec = std::conditional_t<kGroupVectors == 3, TripleVec, PairVec>;

/// A scalar operand of a pair's operator (a constant of the law, a shift).
template <class S> concept PairScalar = std::is_arithmetic_v<S>;

#define RAISC_PAIR_OPERATOR(op)                                                                     \
  template <class A, class B> RAISC_KERNEL auto operator op(const Pair<A, B>& x, const Pair<A, B>& y) { \
    return Pair<decltype(x.a op y.a), decltype(x.b op y.b)>{x.a op y.a, x.b op y.b};                \
  }                                                                                                 \
  template <class A, class B, PairScalar S> RAISC_KERNEL auto operator op(const Pair<A, B>& x, S y) { \
    return Pair<decltype(x.a op y), decltype(x.b op y)>{x.a op y, x.b op y};                        \
  }                                                                                                 \
  template <class A, class B, PairScalar S> RAISC_KERNEL auto operator op(S x, const Pair<A, B>& y) { \
    return Pair<decltype(x op y.a), decltype(x op y.b)>{x op y.a, x op y.b};                        \
  }
RAISC_PAIR_OPERATOR(+)
RAISC_PAIR_OPERATOR(-)
RAISC_PAIR_OPERATOR(*)
RAISC_PAIR_OPERATOR(/)
RAISC_PAIR_OPERATOR(<)
RAISC_PAIR_OPERATOR(>)
RAISC_PAIR_OPERATOR(<=)
RAISC_PAIR_OPERATOR(>=)
RAISC_PAIR_OPERATOR(==)
RAISC_PAIR_OPERATOR(!=)
RAISC_PAIR_OPERATOR(&)
RAISC_PAIR_OPERATOR(|)
RAISC_PAIR_OPERATOR(^)
RAISC_PAIR_OPERATOR(<<)
RAISC_PAIR_OPERATOR(>>)
#undef RAISC_PAIR_OPERATOR

template <class A, class B> RAISC_KERNEL Pair<A, B> broadcast(double x, Pair<A, B>) {
  return {broadcast(x, A{}), broadcast(x, B{})};
}
template <class M, class N, class A, class B> RAISC_KERNEL Pair<A, B> select(Pair<M, N> m, Pair<A, B> a, Pair<A, B> b) {
  return {select(m.a, a.a, b.a), select(m.b, a.b, b.b)};
}
template <class A, class B> RAISC_KERNEL Pair<A, B> abs(Pair<A, B> x) { return {abs(x.a), abs(x.b)}; }
template <class A, class B> RAISC_KERNEL Pair<A, B> max(Pair<A, B> x, Pair<A, B> y) { return {max(x.a, y.a), max(x.b, y.b)}; }
template <class A, class B> RAISC_KERNEL Pair<A, B> min(Pair<A, B> x, Pair<A, B> y) { return {min(x.a, y.a), min(x.b, y.b)}; }
template <class A, class B> RAISC_KERNEL Pair<A, B> sign(Pair<A, B> x) { return {sign(x.a), sign(x.b)}; }
template <class A, class B> RAISC_KERNEL Pair<A, B> sqrt(Pair<A, B> x) { return {sqrt(x.a), sqrt(x.b)}; }
template <class U, class V, class A, class B>
RAISC_KERNEL Pair<A, B> gather(const double* table, Pair<U, V> index, Pair<A, B>) {
  return {gather(table, index.a, A{}), gather(table, index.b, B{})};
}
template <class A, class B> RAISC_KERNEL auto finite(Pair<A, B> x) {
  return Pair<decltype(finite(x.a)), decltype(finite(x.b))>{finite(x.a), finite(x.b)};
}
template <class M> RAISC_KERNEL bool any(Pair<M> m) { return any(m.a | m.b); }
template <class M, class N> RAISC_KERNEL bool any(Pair<M, N> m) { return any(m.a) || any(m.b); }
template <class A, class B> RAISC_KERNEL double lane(const Pair<A, B>& x, int i) { return x[i]; }
template <class A, class B> RAISC_KERNEL void set(Pair<A, B>& v, int i, double x) { v.set(i, x); }

// ---- bit-level helpers (exact operations) ---------------------------------
namespace detail {
RAISC_KERNEL std::int64_t bits(double x) { return std::bit_cast<std::int64_t>(x); }
RAISC_KERNEL IVec bits(Vec x) { return (IVec)x; }
RAISC_KERNEL double from_bits(std::int64_t b, double) { return std::bit_cast<double>(b); }
RAISC_KERNEL Vec from_bits(IVec b, Vec) { return (Vec)b; }
template <class A, class B> RAISC_KERNEL auto bits(Pair<A, B> x) {
  return Pair<decltype(bits(x.a)), decltype(bits(x.b))>{bits(x.a), bits(x.b)};
}
template <class M, class N, class A, class B> RAISC_KERNEL Pair<A, B> from_bits(Pair<M, N> b, Pair<A, B>) {
  return {from_bits(b.a, A{}), from_bits(b.b, B{})};
}
template <class T> using Int = decltype(bits(T{}));

/// The unsigned 64-bit words of a lane type (UVec for Vec, a pair of them
/// for PairVec), and a lane type's doubles from such words' bits.
template <class T> struct UnsignedOf;
template <> struct UnsignedOf<double> { using type = std::uint64_t; };
template <> struct UnsignedOf<Vec> { using type = UVec; };
template <class A, class B> struct UnsignedOf<Pair<A, B>> {
  using type = Pair<typename UnsignedOf<A>::type, typename UnsignedOf<B>::type>;
};
template <class T> using UInt = typename UnsignedOf<T>::type;
RAISC_KERNEL double from_word_bits(std::uint64_t b, double) { return std::bit_cast<double>(b); }
RAISC_KERNEL Vec from_word_bits(UVec b, Vec) { return (Vec)b; }
template <class U, class V, class A, class B> RAISC_KERNEL Pair<A, B> from_word_bits(Pair<U, V> b, Pair<A, B>) {
  return {from_word_bits(b.a, A{}), from_word_bits(b.b, B{})};
}

/// round(x) for |x| < 2^51 by the 1.5 * 2^52 trick (round half to even), exact.
template <class T> RAISC_KERNEL T round_int(T x) {
  const double magic = 6755399441055744.0;
  T y = x + magic;
  return y - magic;
}
/// 2^n for integral-valued n in [-1022, 1023], built in the exponent field.
template <class T> RAISC_KERNEL T exp2_int(T n) {
  const T t = n + (1023.0 + 6755399441055744.0);  // n + 1023 in the low mantissa bits
  return from_bits(bits(t) << 52, T{});
}
template <class T> RAISC_KERNEL T polevl(T x, const double* c, int n) {
  T r = broadcast(c[0], T{});
  for (int i = 1; i <= n; ++i) r = r * x + c[i];
  return r;
}
template <class T> RAISC_KERNEL T p1evl(T x, const double* c, int n) {
  T r = x + c[0];
  for (int i = 1; i < n; ++i) r = r * x + c[i];
  return r;
}
}  // namespace detail

/// e^x (Cephes exp.c).
template <class T> RAISC_KERNEL T exp(T x) {
  using namespace detail;
  static constexpr double P[] = {1.26177193074810590878e-4, 3.02994407707441961300e-2, 9.99999999999999999910e-1};
  static constexpr double Q[] = {3.00198505138664455042e-6, 2.52448340349684104192e-3, 2.27265548208155028766e-1,
                                 2.00000000000000000009e0};
  const double C1 = 6.93145751953125e-1, C2 = 1.42860682030941723212e-6, LOG2E = 1.4426950408889634073599;
  const T xc = min(max(x, broadcast(-708.0, T{})), broadcast(709.78, T{}));
  const T n = round_int(xc * LOG2E);
  T r = xc - n * C1;
  r = r - n * C2;
  const T rr = r * r;
  const T px = r * polevl(rr, P, 2);
  T y = px / (polevl(rr, Q, 3) - px);
  y = 1.0 + 2.0 * y;
  y = y * exp2_int(n - 1.0) * 2.0;  // n reaches 1024 near the top: 2^1024 is not a double
  const T inf = broadcast(HUGE_VAL, T{});
  y = select(x > 709.782712893384, inf, y);
  y = select(x < -708.0, T{}, y);
  return select(x != x, x, y);
}

/// Natural logarithm (Cephes log.c, its |e| <= 2 branch for every exponent).
template <class T> RAISC_KERNEL T log(T x) {
  using namespace detail;
  using I = Int<T>;
  static constexpr double P[] = {1.01875663804580931796e-4, 4.97494994976747001425e-1, 4.70579119878881725854e0,
                                 1.44989225341610930846e1,  1.79368678507819816313e1,  7.70838733755885391666e0};
  static constexpr double Q[] = {1.12873587189167450590e1, 4.52279145837532221105e1, 8.29875266912776603211e1,
                                 7.11544750618563894466e1, 2.31251620126765340583e1};
  const double SQRTH = 0.70710678118654752440;
  // Subnormals: scale by 2^54 first (exact), take 54 off the exponent.
  const auto tiny = x < 2.2250738585072014e-308;
  const T xs = select(tiny, x * 18014398509481984.0, x);
  const I b = bits(xs);
  const I mant_mask = I{} + std::int64_t{0x000fffffffffffff};
  const I half_exp = I{} + std::int64_t{0x3fe0000000000000};
  T m = from_bits((b & mant_mask) | half_exp, T{});                 // in [0.5, 1)
  const I ef = (b >> 52) & (I{} + 0x7ff);                           // biased exponent field
  T e = from_bits(ef | (I{} + std::int64_t{0x4330000000000000}), T{}) - 4503599627370496.0;  // as a double, exact
  e = e - 1022.0 - select(tiny, broadcast(54.0, T{}), T{});
  const auto low = m < SQRTH;
  e = select(low, e - 1.0, e);
  m = select(low, (m + m) - 1.0, m - 1.0);
  const T z = m * m;
  T y = m * (z * polevl(m, P, 5) / p1evl(m, Q, 5));
  y = y - e * 2.121944400546905827679e-4;
  y = y - 0.5 * z;
  T r = m + y;
  r = r + e * 0.693359375;
  const T inf = broadcast(HUGE_VAL, T{});
  r = select(x == inf, inf, r);
  r = select(x == 0.0, -inf, r);
  r = select(x < 0.0, broadcast(NAN, T{}), r);
  return select(x != x, x, r);
}

/// |x|^g for x != 0 as exp(g log|x|), 0 for x = 0.
template <class T> RAISC_KERNEL T abs_pow(T x, double g) {
  const T a = abs(x);
  return select(a == 0.0, T{}, exp(g * log(a)));
}

/// tanh x (Cephes tanh.c): x + x^3 P(x^2)/Q(x^2) for |x| < 0.625, else
/// sign(x) (1 - 2/(e^{2|x|} + 1)), which is exactly +-1 from |x| ~ 19.1 on
/// (Cephes' own cut at 0.5 MAXLOG, 44.01, gives the same); within 2 ulp of
/// the C library's (tests/lane_simulator_test.cpp); tanh(-0) = -0, NaN
/// propagates. Both branches are computed and one selected per lane. The
/// ANN baseline's law (ann_law.hpp), in both of its paths.
template <class T> RAISC_KERNEL T tanh(T x) {
  static constexpr double P[] = {-9.64399179425052238628e-1, -9.92877231001918586564e1, -1.61468768441708447952e3};
  static constexpr double Q[] = {1.12811678491632931402e2, 2.23548839060100448583e3, 4.84406305325125486048e3};
  const T z = abs(x);
  const T s = x * x;
  const T small = x + (x * s) * (detail::polevl(s, P, 2) / detail::p1evl(s, Q, 3));
  T large = 1.0 - 2.0 / (exp(2.0 * z) + 1.0);
  large = select(x < 0.0, -large, large);
  return select(z >= 0.625, large, select(z == 0.0, x, small));  // x + (+0) would lose -0's sign
}

/// |x| with the sign bit of s (std::copysign, per lane).
RAISC_KERNEL double copysign(double x, double s) { return std::copysign(x, s); }
template <class T> RAISC_KERNEL T copysign(T x, T s) {
  using namespace detail;
  const auto sign_bit = bits(T{}) | INT64_MIN;  // (broadcast(-0.0) is +0: it adds to a zero vector)
  return from_bits((bits(x) & ~sign_bit) | (bits(s) & sign_bit), T{});
}

/// std::round (halves away from zero) without the library call the
/// baseline instruction set needs, and without a branch on the fraction (a
/// noisy reading's fraction is random, so such a branch mispredicts):
/// trunc(x + copysign(0.5 - 2^-54, x)). The addition rounds to nearest, so
/// it carries x past the next whole number exactly when |frac x| >= 0.5;
/// copysign keeps the sign of a zero. The same bits as std::round (checked
/// against it on 2.4e8 values: random magnitudes 2^-60..2^60, random bit
/// patterns, every k + 0.5 for |k| <= 5e6 and its neighbours, and the
/// spacings 0.25..1 near 2^40..2^63). The sensors' quantiser (sensor_law.hpp).
RAISC_KERNEL double round_half_away(double x) {
  if (!(std::abs(x) < 4.5e15)) return std::round(x);  // already whole, inf or NaN
  const double t = static_cast<double>(static_cast<long long>(x + std::copysign(0.49999999999999994, x)));
  return std::copysign(t, x);
}
/// Each lane rounded toward zero, exactly (inf and NaN pass): one
/// vroundpd (vrndscalepd with AVX-512) where the lane kernels have SSE4.1's
/// rounding instruction, as the AVX2 and AVX-512 builds do; kNativeTrunc
/// says whether.
#if defined(__AVX2__) && (RAISC_LANES == 2 || RAISC_LANES == 4 || (RAISC_LANES == 8 && defined(__AVX512F__)))
inline constexpr bool kNativeTrunc = true;
RAISC_KERNEL Vec trunc(Vec x) {
#if RAISC_LANES == 2
  return (Vec)_mm_round_pd((__m128d)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
#elif RAISC_LANES == 4
  return (Vec)_mm256_round_pd((__m256d)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
#else
  return (Vec)_mm512_roundscale_pd((__m512d)x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
#endif
}
#else
inline constexpr bool kNativeTrunc = false;
#endif
template <class A, class B> RAISC_KERNEL Pair<A, B> trunc(Pair<A, B> x) { return {trunc(x.a), trunc(x.b)}; }

/// The same per lane. With kNativeTrunc, trunc(x + copysign(0.5 - 2^-54,
/// x)) as written above, for every x (|x| >= 2^52 is whole and the addition
/// leaves it so; between 2^51 and 2^52 it rounds to the next half as the
/// scalar form's does); otherwise the truncation as round_int (exact for
/// |v| < 2^51) stepped back towards zero where it rounded away, and a lane
/// of |x| >= 2^50 (or NaN) sends the whole vector through the scalar form,
/// lane by lane.
template <class T> RAISC_KERNEL T round_half_away(T x) {
  const T v = x + copysign(broadcast(0.49999999999999994, T{}), x);
  if constexpr (kNativeTrunc) {
    return copysign(trunc(v), x);
  } else {
    if (any(~(abs(x) < 0x1p50))) {
      double w[sizeof(T) / sizeof(double)];
      std::memcpy(w, &x, sizeof w);
      for (double& e : w) e = round_half_away(e);
      T r;
      std::memcpy(&r, w, sizeof r);
      return r;
    }
    const T n = detail::round_int(v);
    const T t = select(abs(n) > abs(v), n - sign(v), n);
    return copysign(t, x);
  }
}

// ---- structs of lanes: S<double> per lane <-> S<W> ------------------------
// S is a struct template whose members are all T (a law's coefficients, a
// run's sums): one scalar struct per lane gathers into one struct of lane
// vectors, and back.

/// A tag naming the number type of a lane group (double: one run), for
/// overloads that build a group's parts (Controller::lanes, Estimator::lanes).
template <class W>
struct Width {};

/// The lanes of a vector type: 1 for double (one run), kLanes for Vec, 2
/// kLanes for PairVec, 3 kLanes for TripleVec.
template <class W>
inline constexpr int kWidth = static_cast<int>(sizeof(W) / sizeof(double));

/// A struct of T members, one lane per scalar struct: S<double> x lanes -> S<W>.
template <template <class> class S, class W>
S<W> gather(const std::array<const S<double>*, static_cast<std::size_t>(kWidth<W>)>& p) {
  constexpr std::size_t n = sizeof(S<double>) / sizeof(double);
  static_assert(sizeof(S<W>) == n * sizeof(W), "a struct of T members only");
  double tmp[n];
  W out[n];
  for (int l = 0; l < kWidth<W>; ++l) {
    std::memcpy(tmp, p[static_cast<std::size_t>(l)], sizeof tmp);
    for (std::size_t j = 0; j < n; ++j) set(out[j], l, tmp[j]);
  }
  S<W> r;
  std::memcpy(&r, out, sizeof r);
  return r;
}

/// Lane l of a struct of T members: S<W> -> S<double> (gather's inverse).
template <template <class> class S, class W>
S<double> lane_of(const S<W>& v, int l) {
  constexpr std::size_t n = sizeof(S<double>) / sizeof(double);
  static_assert(sizeof(S<W>) == n * sizeof(W), "a struct of T members only");
  W in[n];
  double tmp[n];
  std::memcpy(in, &v, sizeof in);
  for (std::size_t j = 0; j < n; ++j) tmp[j] = lane(in[j], l);
  S<double> r;
  std::memcpy(&r, tmp, sizeof r);
  return r;
}

/// Lane l of a struct of T members set from x (the other lanes kept).
template <template <class> class S, class W>
void set_lane(S<W>& v, int l, const S<double>& x) {
  constexpr std::size_t n = sizeof(S<double>) / sizeof(double);
  static_assert(sizeof(S<W>) == n * sizeof(W), "a struct of T members only");
  W all[n];
  double tmp[n];
  std::memcpy(all, &v, sizeof all);
  std::memcpy(tmp, &x, sizeof tmp);
  for (std::size_t j = 0; j < n; ++j) set(all[j], l, tmp[j]);
  std::memcpy(&v, all, sizeof all);
}

}  // namespace raisc::simd

namespace raisc {
using simd::Width;
}  // namespace raisc

#pragma GCC diagnostic pop
