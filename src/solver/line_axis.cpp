// softmotion — an axis of a phase-synchronised motion written from its line
// (include/softmotion/detail/phase_sync.hpp).
#include "profile_writer.hpp"
#include "softmotion/detail/phase_sync.hpp"

namespace softmotion::detail {

void write_line_axis(const Profile& line, const State& start, double u, Profile& out) noexcept {
  out.reset(start);
  int n = 0;
  for (int k = 0; k < line.phase_count(); ++k) {
    const State& s = line.phase_start_state(k + 1);
    n = ProfileWriter::put(out, n, line.phase(k).duration, u * line.phase(k).jerk,
                           State{start.position + u * s.position, u * s.velocity, u * s.acceleration},
                           line.phase_start_time(k + 1));
  }
  ProfileWriter::set_count(out, n);
  out.set_brake_phase_count(line.brake_phase_count());
}

}  // namespace softmotion::detail
