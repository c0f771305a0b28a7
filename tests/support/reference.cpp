// softmotion tests — independent profile checks.
#include "support/reference.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "softmotion/core/integrate.hpp"
#include "softmotion/core/tolerance.hpp"
#include "support/random_problems.hpp"

namespace softmotion::testing {

namespace {

struct LState {
  long double p, v, a;
};

// Profile semantics (core/integrate.hpp): an acceleration that is zero within
// the rounding of a + j t is exactly zero at the end of a phase.
LState step(const LState& s, long double t, long double j) {
  const double a = static_cast<double>(s.a);
  const double a_end = accumulate_acceleration(a, static_cast<double>(t), static_cast<double>(j));
  return LState{s.p + s.v * t + s.a * t * t / 2 + j * t * t * t / 6, s.v + s.a * t + j * t * t / 2,
                a_end == 0.0 ? 0.0L : s.a + j * t};
}

std::string fmt(const char* what, double got, double want, double tol) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s = %.17g, expected %.17g (tolerance %.3g, error %.3g)", what, got, want, tol,
                std::fabs(got - want));
  return buf;
}

}  // namespace

State integrate_independently(const Profile& profile) {
  const State& s0 = profile.start_state();
  LState s{s0.position, s0.velocity, s0.acceleration};
  for (int i = 0; i < profile.phase_count(); ++i) s = step(s, profile.phase(i).duration, profile.phase(i).jerk);
  return State{static_cast<double>(s.p), static_cast<double>(s.v), static_cast<double>(s.a)};
}

::testing::AssertionResult ProfileIsValid(const Profile& profile, const AxisProblem& problem,
                                          const CheckOptions& options) {
  const AxisLimits& l = problem.limits;
  const double vs = std::fmax(l.max_velocity, -l.min_velocity);
  const double as = std::fmax(l.max_acceleration, -l.min_acceleration);
  const double tv0 = tolerance::scaled(tolerance::kLimit, vs);
  const double ta0 = tolerance::scaled(tolerance::kLimit, as);
  auto fail = [&](const std::string& msg) {
    return ::testing::AssertionFailure() << msg << "\n  problem " << describe_problem(problem) << "\n  "
                                         << profile.phase_count() << " phases (" << profile.brake_phase_count()
                                         << " brake), duration " << profile.duration();
  };
  const State& s0 = profile.start_state();
  if (s0.position != problem.current.position || s0.velocity != problem.current.velocity ||
      s0.acceleration != problem.current.acceleration) {
    return fail("profile does not start at the current state");
  }
  // A phase-synchronised axis is integrated from its line's start (CheckOptions).
  LState s{s0.position, static_cast<long double>(s0.velocity) + options.start_velocity_shift,
           static_cast<long double>(s0.acceleration) + options.start_acceleration_shift};
  double t0 = 0;
  double path = 0;             // approximate distance travelled so far
  double velocity_travel = 0;  // approximate total velocity change so far
  double velocity_drift = 0;   // that velocity change times the time it is carried on
  // Acceleration changes |j_k| t_k, ending at τ_k: sums of Δ, Δ τ, Δ τ² (see the end check).
  double accel_s0 = 0, accel_s1 = 0, accel_s2 = 0;
  for (int i = 0; i < profile.phase_count(); ++i) {
    const Phase ph = profile.phase(i);
    if (!(ph.duration >= 0) || !std::isfinite(ph.duration)) return fail("phase " + std::to_string(i) + " has a bad duration");
    if (!(std::fabs(ph.jerk) <= l.max_jerk * (1 + 1e-12))) {
      return fail(fmt(("|jerk| of phase " + std::to_string(i)).c_str(), std::fabs(ph.jerk), l.max_jerk, 0));
    }
    const bool after_brake = i >= profile.brake_phase_count();
    if (after_brake) {
      // Exact velocity extremum inside the phase plus dense samples.
      auto check_state = [&](const LState& x, double at) -> std::string {
        const double v = static_cast<double>(x.v), a = static_cast<double>(x.a);
        // Beyond kLimit: the rounding carried on from earlier phases (see the end check).
        const double carried_v = tolerance::kTravelRelative * (velocity_travel + std::fmax(0.0, at * accel_s0 - accel_s1));
        const double carried_a = tolerance::kTravelRelative * accel_s0;
        const double tv = tv0 + carried_v, ta = ta0 + carried_a;
        char buf[160];
        if (v > l.max_velocity + tv || v < l.min_velocity - tv) {
          std::snprintf(buf, sizeof buf, "velocity %.17g outside [%.17g, %.17g] at t = %.17g", v, l.min_velocity,
                        l.max_velocity, at);
          return buf;
        }
        if (a > l.max_acceleration + ta || a < l.min_acceleration - ta) {
          std::snprintf(buf, sizeof buf, "acceleration %.17g outside [%.17g, %.17g] at t = %.17g", a,
                        l.min_acceleration, l.max_acceleration, at);
          return buf;
        }
        return {};
      };
      if (ph.jerk != 0) {
        const long double tau = -s.a / ph.jerk;
        if (tau > 0 && tau < ph.duration) {
          const std::string e = check_state(step(s, tau, ph.jerk), t0 + static_cast<double>(tau));
          if (!e.empty()) return fail(e);
        }
      }
      for (int k = 1; k <= options.samples_per_phase; ++k) {
        const long double tau = ph.duration * k / static_cast<long double>(options.samples_per_phase);
        const std::string e = check_state(step(s, tau, ph.jerk), t0 + static_cast<double>(tau));
        if (!e.empty()) return fail(e);
      }
    }
    // Profile::at_time must agree with the independent integration mid-phase, at
    // the instant the double time asked for really is: t0 + mid rounds by half an
    // ulp of t0 (4.5e-13 s at 6300 s), which at a jerk of 1e9, 1e-5 s into a ramp,
    // moves the velocity by 5e-9 (fuzzing).
    const long double mid = ph.duration / 2;
    const LState m = step(s, mid, ph.jerk);
    const double t_query = t0 + static_cast<double>(mid);
    const long double asked = std::fmin(static_cast<long double>(t_query) - t0, static_cast<long double>(ph.duration));
    const LState mq = step(s, asked, ph.jerk);
    const Sample smp = profile.at_time(t_query);
    // Rounding of the library's double accumulation grows with the path length.
    path += static_cast<double>((fabsl(s.v) + fabsl(m.v)) * mid);
    const double pscale = std::fabs(static_cast<double>(m.p)) + std::fabs(problem.target.position) + 1 + 1e-3 * path;
    // Rounding carried on from earlier phases (the end check below explains the terms).
    const double tm = t0 + static_cast<double>(mid);
    const double accel_v = std::fmax(0.0, tm * accel_s0 - accel_s1);
    const double accel_p = std::fmax(0.0, 0.5 * (tm * tm * accel_s0 - 2 * tm * accel_s1 + accel_s2));
    const double drift =
        tolerance::kTravelRelative * (velocity_drift + velocity_travel * static_cast<double>(mid) + accel_p);
    // (In the first phase at_time integrates the axis's own start, not the shifted one.)
    const double shift_p = i == 0 ? std::fabs(options.start_velocity_shift) * t_query +
                                        0.5 * std::fabs(options.start_acceleration_shift) * t_query * t_query
                                  : 0.0;
    const double shift_v = i == 0 ? std::fabs(options.start_acceleration_shift) * t_query : 0.0;
    if (std::fabs(smp.position - static_cast<double>(mq.p)) > 1e-9 * pscale + drift + shift_p ||
        std::fabs(smp.velocity - static_cast<double>(mq.v)) >
            1e-9 * (vs + std::fabs(static_cast<double>(mq.v))) + tolerance::kTravelRelative * accel_v + shift_v) {
      char buf[240];
      std::snprintf(buf, sizeof buf, " (at t = %.17g: p %.17g, v %.17g; integrated p %.17g, v %.17g)", t_query,
                    smp.position, smp.velocity, static_cast<double>(mq.p), static_cast<double>(mq.v));
      return fail("Profile::at_time disagrees with the integration in phase " + std::to_string(i) + buf);
    }
    const LState e = step(s, ph.duration, ph.jerk);
    path += static_cast<double>((fabsl(m.v) + fabsl(e.v)) * mid);
    // The velocity may be off by kTravelRelative * velocity_travel (tolerance.hpp), and
    // such an error moves the position by itself times the time it persists.
    velocity_drift += velocity_travel * ph.duration;
    velocity_travel += static_cast<double>((fabsl(s.a) + 2 * fabsl(m.a) + fabsl(e.a)) * mid / 2);
    s = e;
    t0 += ph.duration;
    const double da = std::fabs(ph.jerk) * ph.duration;
    accel_s0 += da;
    accel_s1 += da * t0;
    accel_s2 += da * t0 * t0;
  }
  if (options.check_end) {
    // An acceleration reached by a jerk ramp carries the rounding of the change,
    // about kTravelRelative * Δ: an acceleration ramped by 3e3 and then held for
    // 2.5e3 s puts the exact-arithmetic end 2e-7 from the stored double states
    // (fuzzing). With T the duration: Σ Δ_k (T - τ_k) on the velocity and
    // Σ Δ_k (T - τ_k)² / 2 on the position.
    const double T = t0;
    const double accel_v = std::fmax(0.0, T * accel_s0 - accel_s1);
    const double accel_p = std::fmax(0.0, 0.5 * (T * T * accel_s0 - 2 * T * accel_s1 + accel_s2));
    const double pscale = std::fmax(std::fmax(std::fabs(problem.current.position), std::fabs(problem.target.position)),
                                    options.end_position_scale);
    const double tp = tolerance::scaled(tolerance::kPosition, pscale) +
                      tolerance::kTravelRelative * (path + velocity_drift + accel_p);
    const double tvv =
        tolerance::scaled(tolerance::kVelocity, vs) + tolerance::kTravelRelative * (velocity_travel + accel_v);
    const double taa = tolerance::scaled(tolerance::kAcceleration, as);
    const double p = static_cast<double>(s.p), v = static_cast<double>(s.v), a = static_cast<double>(s.a);
    if (options.check_position && std::fabs(p - problem.target.position) > tp) {
      return fail(fmt("end position", p, problem.target.position, tp));
    }
    if (std::fabs(v - problem.target.velocity) > tvv) return fail(fmt("end velocity", v, problem.target.velocity, tvv));
    if (std::fabs(a - problem.target.acceleration) > taa) {
      return fail(fmt("end acceleration", a, problem.target.acceleration, taa));
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace softmotion::testing
