// softmotion — |x| in constant expressions, and max(a, b), without a branch.
#pragma once

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace softmotion::detail {

/// |x|, usable in constant expressions. GCC and Clang evaluate __builtin_fabs
/// there too, and it compiles to a mask, where `x < 0 ? -x : x` compiled to a
/// branch on the sign: mispredicted on every other phase of a profile build, whose
/// accelerations change sign from problem to problem.
constexpr double magnitude(double x) noexcept {
#if defined(__GNUC__) || defined(__clang__)
  return __builtin_fabs(x);
#else
  return x < 0 ? -x : x;
#endif
}

/// a > b ? a : b (b when either is NaN), as one maxsd where SSE2 is there: gcc
/// compiled the conditional to a branch where its operands were also needed
/// apart, and which of two accelerations is the larger changes from problem to
/// problem (the velocity pulse's larger end acceleration: 1.35 mispredictions a
/// general solve under callgrind's branch simulation). MAXSD returns its first
/// operand when it is the greater, else its second: the conditional exactly.
inline double larger(double a, double b) noexcept {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
  return a > b ? a : b;
#endif
}

/// x > y ? a : b (b when either is NaN), as a compare mask where SSE2 is there,
/// for selections on the sign of a state that gcc compiles to branches.
inline double if_greater(double x, double y, double a, double b) noexcept {
#if defined(__SSE2__)
  const __m128d mask = _mm_cmpgt_sd(_mm_set_sd(x), _mm_set_sd(y));
  return _mm_cvtsd_f64(_mm_or_pd(_mm_and_pd(mask, _mm_set_sd(a)), _mm_andnot_pd(mask, _mm_set_sd(b))));
#else
  return x > y ? a : b;
#endif
}

}  // namespace softmotion::detail
