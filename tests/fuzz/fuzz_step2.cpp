// softmotion fuzzing — step 2: a profile of a given duration (solve_for_duration,
// solve_velocity_for_duration) for durations in and around the DurationSet of step 1.
//
// Checked for up to four durations per input, picked at the set's edges (t_min and
// the blocked-interval ends exactly, ± a few ulps, ± 1e-12 .. 1e-6 relative), inside
// blocked intervals, over two hours, at kMaxDuration and beyond, and invalid:
//  * a duration that is NaN, infinite, negative or above tolerance::kMaxDuration
//    gets ErrorInvalidDuration (an invalid problem: validate()'s code);
//  * otherwise the answer is Finished or ErrorDurationInfeasible (ErrorOutOfRange
//    only beyond the supported range of ALGORITHM.md §8), and away from the set's
//    edges DurationSet::contains(T) ⇔ Finished (contains ⇒ Finished beyond 1e-9
//    relative of an edge, Finished ⇒ contains beyond 1e-6: the set may be
//    conservative by what the end-state tolerance lets the duration move, and
//    below t_min altogether when the exact optimum never leaves the position
//    tolerance, optimum_within_position_tolerance in fuzz_check.hpp);
//  * a profile is finite, valid (reference checker) and lasts T.
#include <cstddef>
#include <cstdint>

#include "fuzz_check.hpp"
#include "fuzz_input.hpp"

namespace softmotion::fuzz {
namespace {

bool invalid_duration(double T) noexcept { return !std::isfinite(T) || T < 0 || T > tolerance::kMaxDuration; }

void check(Bytes& b, const Options& o, const AxisProblem& p0, bool velocity) {
  AxisProblem p = p0;
  if (velocity) p.target.position = p.current.position;
  const std::string in = std::string(velocity ? "solve_velocity_for_duration" : "solve_for_duration") + "\n" + row(p);
  const Validation v = validate(p);
  Profile opt;
  DurationSet ds;
  const Result r1 = velocity ? solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, opt, &ds)
                             : solve_min_time(p, opt, &ds);
  if (r1 != Result::Finished) ds = DurationSet{1.0, 0, {}};  // still probe some durations
  for (int k = 0; k < 4 && (k == 0 || !b.exhausted()); ++k) {
    const double T = duration_near(b, o, ds);
    const std::string at = in + "\nT = " + number(T);
    decoded(at);
    Profile prof;
    const Result r = velocity ? solve_velocity_for_duration(p.current, p.target.velocity, p.target.acceleration,
                                                            p.limits, T, prof)
                              : solve_for_duration(p, T, prof);
    if (!v.ok()) {
      // Both the problem and the duration may be bad: either report is clean.
      if (r != v.code && !(invalid_duration(T) && r == Result::ErrorInvalidDuration)) {
        finding(std::string("validate() says ") + to_string(v.code) + ", step 2 " + to_string(r), at);
      }
      continue;
    }
    if (invalid_duration(T)) {
      if (r != Result::ErrorInvalidDuration) finding(std::string("invalid duration answered with ") + to_string(r), at);
      continue;
    }
    // Beyond the supported range step 1's reachability test of a forward-only axis is
    // exact (it brakes at min_acceleration: a start at 0.052 against -1e-9 stops 1.4e15
    // past its target), while step 2 answers a profile that reaches the target within
    // the end-state and limit tolerances of that scale (positions at 1e12; the limit
    // tolerance scaled by max(a_max, -a_min) = 1e12: an acceleration of -0.13 is
    // within it; 3 findings). Either is the range's contract (a valid profile or a
    // clear code), so there the step-2 profile is held to that contract instead.
    if (r1 == Result::ErrorPositionUnreachable && r == Result::Finished && !in_supported_range(p, T)) {
      const std::string e = profile_problem(prof, p, !velocity);
      if (!e.empty()) finding("profile: " + e, at);
      if (!close(prof.duration(), T)) finding("the profile lasts " + number(prof.duration()), at);
      continue;
    }
    if (r1 == Result::ErrorPositionUnreachable || r1 == Result::ErrorTargetUnreachable) {
      if (r != Result::ErrorDurationInfeasible && r != r1) {
        finding(std::string("step 1 says ") + to_string(r1) + ", step 2 " + to_string(r), at);
      }
      if (r1 == Result::ErrorTargetUnreachable && !keeps_acceleration_sign(p)) {
        finding("error_target_unreachable for a motion free to change the sign of its acceleration", at);
      }
      continue;
    }
    if (r1 == Result::ErrorOutOfRange && out_of_range_allowed(p)) continue;
    if (r1 != Result::Finished) finding(std::string("step 1 failed on a valid input: ") + to_string(r1), at);
    if (r == Result::ErrorOutOfRange && (T > 1e4 || out_of_range_allowed(p))) continue;  // (a blend beyond 1e4 s)
    if (r != Result::Finished && r != Result::ErrorDurationInfeasible) {
      finding(std::string("step 2 answered ") + to_string(r), at);
    }
    // contains(T) ⇒ step 2 succeeds: strict outside the rounding band (the
    // synchronisation relies on it). Step 2 ⇒ contains(T): the set may be
    // conservative at its edges by as much as the end-state tolerance lets the
    // duration move (at p = 1e4 the position tolerance is 1e-4, and a profile 1e-8 s
    // shorter than t_min still lands within it), so only beyond 1e-6 relative.
    const double d = distance_to_edge(ds, T);
    // Beyond the supported range the set and step 2 may disagree near rounding-sized
    // motions (a position tolerance of 100 at 1e10): a valid profile or a clear code
    // is the contract there, and the synchronisation answers a refusal with a code.
    const bool in_range = in_supported_range(p, T);
    // (Finished below t_min is not held against the set when the exact optimum
    // never leaves the position tolerance, optimum_within_position_tolerance, nor
    // when the exact set of a target within the end tolerances contains T,
    // tolerance_admits_earlier: t_min is exact for the target itself.)
    const bool early_ok = !velocity && T < ds.t_min && r == Result::Finished &&
                          (optimum_within_position_tolerance(opt, p) || tolerance_admits_earlier(p, prof, T));
    const bool must_agree =
        in_range && !early_ok && (ds.contains(T) ? d > edge_band(T) : d > 1e-6 * (T > 1 ? T : 1));
    if (must_agree && ds.contains(T) != (r == Result::Finished)) {
      finding(std::string("DurationSet::contains(T) = ") + (ds.contains(T) ? "true" : "false") + " but step 2 gives " +
                  to_string(r) + "; set t_min " + number(ds.t_min) + ", " + std::to_string(ds.n_blocked) +
                  " blocked" +
                  (ds.n_blocked > 0 ? " (" + number(ds.blocked[0].lo) + ", " + number(ds.blocked[0].hi) + ")" : "") +
                  (ds.n_blocked > 1 ? " (" + number(ds.blocked[1].lo) + ", " + number(ds.blocked[1].hi) + ")" : ""),
              at);
    }
    if (r != Result::Finished) continue;
    const std::string e = profile_problem(prof, p, !velocity);
    if (!e.empty()) finding("profile: " + e, at);
    if (!close(prof.duration(), T)) finding("the profile lasts " + number(prof.duration()), at);
  }
}

}  // namespace
}  // namespace softmotion::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace softmotion::fuzz;
  Bytes b(data, size);
  const Header h = read_header(b);
  const std::uint8_t mode = h.mode;
  const Options& o = h.options;
  const softmotion::AxisProblem p = axis_problem(b, o);
  check(b, o, p, (mode & 2) != 0);
  return 0;
}
