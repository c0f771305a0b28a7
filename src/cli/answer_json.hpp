// softmotion CLI — calculation result → one JSON line (the output layer).
#pragma once

#include <cstddef>
#include <ostream>
#include <vector>

#include "problem_json.hpp"
#include "softmotion/profile/profile.hpp"
#include "softmotion/path/path_trajectory.hpp"
#include "softmotion/sync/trajectory.hpp"

namespace softmotion::cli {

/// What the calculation produces for one problem. Reused from call to call
/// (bench), so its vectors keep their capacity and a successful calculation
/// does not allocate.
struct CliAnswer {
  bool ok = false;
  CliError error;                                 ///< set when !ok
  double duration = 0.0;                          ///< [s] of the whole motion
  std::vector<double> independent_min_durations;  ///< [s] time-optimal duration of each axis on its own
  std::vector<Profile> profiles;                  ///< one per axis
  std::vector<bool> end_state_holdable;           ///< per axis: Trajectory::end_state_holdable
  Synchronization synchronization = Synchronization::Time;  ///< the one applied (phase may fall back to time)
  bool norm_limits_per_axis = false;              ///< norm limits enforced per axis (the motion was not a line)
  bool is_path = false;                           ///< a motion through via points (then `path` holds it)
  PathTrajectory<Dynamic> path;                   ///< the path, with one transition report per via point
  Input<Dynamic> input{1};                        ///< scratch: the library input, keeps its capacity
  Trajectory<Dynamic> trajectory{1};              ///< scratch: the library output, keeps its capacity

  /// Back to "no answer", keeping the capacity.
  void reset() noexcept {
    ok = false;
    error.result.clear();
    error.message.clear();
    duration = 0.0;
    independent_min_durations.clear();
    profiles.clear();
    end_state_holdable.clear();
    is_path = false;
  }
};

/// What `solve` adds to a successful answer.
struct OutputOptions {
  bool profiles = false;       ///< --profiles: start state and every phase of every axis
  double sample_period = 0.0;  ///< --sample DT [s]; 0 for no samples
};

/// Most samples one answer may carry (--sample); beyond it the line fails
/// rather than printing gigabytes.
inline constexpr std::size_t kMaxSamples = 1000000;

/// Samples of a motion of `duration` at period `dt`: 0, dt, 2 dt, … (< duration)
/// and `duration` itself. The count is computed in floating point first, so
/// absurd ratios do not overflow; `count` receives it when it is <= kMaxSamples.
[[nodiscard]] bool sample_count(double duration, double dt, std::size_t& count) noexcept;

/// Write `{"id":…,"result":"ok","duration":…,…}` and a newline, then flush.
/// Doubles print with nlohmann's shortest round-trip formatting (parsing the
/// text gives back the same double). The caller has checked sample_count().
void write_answer(std::ostream& out, const Json& id, const CliAnswer& answer, const OutputOptions& options);

/// Write `{"id":…,"result":…,"message":…}` and a newline, then flush.
void write_error(std::ostream& out, const Json& id, const CliError& error);

}  // namespace softmotion::cli
