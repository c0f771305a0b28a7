// softmotion — direct writes into a Profile for closed forms that know their
// phases' end states (internal).
#pragma once

#include "softmotion/profile/profile.hpp"

namespace softmotion::detail {

/// A closed form whose phase-end states it can state exactly — the same values
/// Profile::append would integrate, bit for bit — writes them here without the
/// sequential re-integration (each phase's acceleration waits for the previous
/// one's there). The caller guarantees the class invariant.
struct ProfileWriter {
  /// Phase at slot `n` (duration d >= 0, jerk j, end state `end` at time `t_end`);
  /// returns the next slot: n + 1, or n when d = 0 (the slot is overwritten next,
  /// so that a phase that vanishes costs no branch).
  static int put(Profile& p, int n, double d, double j, const State& end, double t_end) noexcept {
    p.d_[n] = d;
    p.j_[n] = j;
    p.t_[n + 1] = t_end;
    p.s_[n + 1] = end;
    return n + (d > 0.0 ? 1 : 0);
  }
  /// The phase count, after the last put.
  static void set_count(Profile& p, int n) noexcept { p.n_ = n; }
};

}  // namespace softmotion::detail
