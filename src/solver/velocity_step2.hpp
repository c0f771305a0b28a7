// softmotion — velocity interface internals shared by the velocity entry points.
#pragma once

#include "brake.hpp"
#include "prepared.hpp"
#include "problem.hpp"
#include "softmotion/profile/duration_set.hpp"

namespace softmotion::detail {

/// A validated velocity-interface problem after the brake (q.D unused).
struct VelocityPrepared {
  Brake brake;
  Problem1 q;
  Tolerances tol;
};

/// Validate (unless the caller already did: `validated`) and set up.
Result prepare_velocity(const State& current, double vf, double af, const AxisLimits& L, VelocityPrepared& out,
                        bool validated = false) noexcept;

/// The last word on a Finished velocity-interface answer beyond the supported range
/// (check_beyond_range without the end position, which is free).
Result check_velocity_beyond_range(const State& start, const VelocityPrepared& vp, Result r,
                                   const Profile& profile) noexcept;


/// Profile = brake phases then the candidate's phases.
void build_velocity_profile(const State& start, const Brake& brake, const Candidate& c, Profile& profile) noexcept;

/// A valid profile of duration T (after the brake) reaching (vf, af); false when none of the shapes does.
bool velocity_for_duration(const Problem1& q, double T, const Tolerances& tol, Candidate& out) noexcept;

/// Durations (after the brake) the velocity problem can take; t_opt is its time-optimal duration.
void velocity_durations(const Problem1& q, const Tolerances& tol, double t_opt, DurationSet& ds) noexcept;

}  // namespace softmotion::detail
