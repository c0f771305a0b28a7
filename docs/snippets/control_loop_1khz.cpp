// A 1 kHz controller: the online generator re-plans whenever the target changes.
#include <softmotion/softmotion.hpp>

#include <cstdio>

int main() {
  constexpr double kPeriod = 0.001;  // [s]
  softmotion::OnlineGenerator<3> generator(kPeriod);
  softmotion::Input<3> input;
  softmotion::Output<3> output;
  input.target_position << 0.3, -0.2, 0.1;  // [m]
  input.max_velocity.setConstant(0.15);
  input.max_acceleration.setConstant(0.3);
  input.max_jerk.setConstant(0.9);

  softmotion::Result r = softmotion::Result::Working;
  for (int cycle = 0; cycle < 20000 && r == softmotion::Result::Working; ++cycle) {
    if (cycle == 500) input.target_position << 0.1, 0.1, 0.1;  // a new target mid-motion
    r = generator.update(input, output);  // noexcept, no allocation
    if (!softmotion::succeeded(r)) {
      std::printf("error: %s\n", softmotion::to_string(r));
      return 1;
    }
    // send_to_drives(output.new_position, output.new_velocity, output.new_acceleration);
    if (output.new_calculation) {
      std::printf("cycle %d: re-planned in %.1f us, %.3f s to go\n", cycle, output.calculation_duration_us,
                  output.trajectory.duration());
    }
    output.pass_to_input(input);  // this cycle's output is the next cycle's current state
  }
  return r == softmotion::Result::Finished && (input.current_position - input.target_position).norm() < 1e-8 ? 0 : 2;
}
