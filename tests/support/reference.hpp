// softmotion tests — independent checks of a profile (STYLE.md §3.6).
//
// Integrates the phases again in long double (not with softmotion::integrate),
// samples densely inside every phase, and checks the limits, the end state and
// the consistency of Profile::at_time with the integration.
#pragma once

#include <gtest/gtest.h>

#include "softmotion/solver/solver.hpp"

namespace softmotion::testing {

struct CheckOptions {
  int samples_per_phase = 8;   // dense samples inside each phase, besides the exact extrema
  bool check_end = true;       // compare the end state with the target
  bool check_position = true;  // false for velocity-interface profiles
  // A phase-synchronised axis follows its line's stored states (write_line_axis):
  // its start velocity and acceleration are u_i times the line's only within the
  // collinearity test, and from its second phase on its states are u_i times the
  // line's. The motion checked is then the one from the line's start: the
  // integration starts at the start state plus these shifts (u_i times the line's
  // start values minus the axis's own; 0 for any other axis), and at_time in the
  // first phase, which still integrates the axis's own start, may differ from it by
  // the shifts carried, |dv| t + |da| t²/2 in the position and |da| t in the velocity.
  double start_velocity_shift = 0;
  double start_acceleration_shift = 0;
  // At least this scale for the end position's tolerance (a phase-synchronised
  // axis's displacement: it ends within u_i times its line's tolerance).
  double end_position_scale = 0;
};

/// The profile starts at problem.current, every phase has |jerk| <= max_jerk, the
/// limits hold after the brake phases (between samples too) and the end state is
/// the target, all within core/tolerance.hpp.
::testing::AssertionResult ProfileIsValid(const Profile& profile, const AxisProblem& problem,
                                          const CheckOptions& options = {});

/// End state of the profile by long-double integration of its phases.
State integrate_independently(const Profile& profile);

}  // namespace softmotion::testing
