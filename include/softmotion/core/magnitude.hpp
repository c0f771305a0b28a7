// softmotion — |x| in constant expressions, without a branch.
#pragma once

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

}  // namespace softmotion::detail
