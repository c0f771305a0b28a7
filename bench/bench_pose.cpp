// softmotion benchmarks — the pose layer: a point-to-point pose move (the exact
// geodesic), a move from a random twist (the rotation-vector formulation with its
// certificate), and online pose updates, steady and re-planning; plus the cost of
// sampling a pose trajectory (at_time, what a controller calls every cycle).
#include "bench_common.hpp"
#include "softmotion/pose/pose_online.hpp"
#include "softmotion/pose/pose_planner.hpp"
#include "support/random_poses.hpp"

namespace softmotion::bench {
namespace {

enum class Kind { RestToRest, AnyTwist };

const std::vector<PoseInput>& pool(Kind kind) {
  static std::vector<PoseInput> pools[2];
  auto& p = pools[static_cast<int>(kind)];
  if (p.empty()) {
    testing::Rng rng(kSeed + 400 + static_cast<std::uint64_t>(kind));
    while (p.size() < kPoolSize) {
      PoseInput in;
      in.limits = testing::random_pose_limits(rng, rng.chance(0.3));
      in.current_pose = Pose{testing::random_vector(rng, -1, 1), testing::random_quaternion(rng)};
      in.target_pose = Pose{testing::random_vector(rng, -1, 1), testing::random_quaternion(rng)};
      if (kind == Kind::AnyTwist) {
        in.current_twist.angular = testing::random_in_ball(rng, in.limits.max_angular_velocity);
        in.current_twist.linear = testing::random_in_ball(rng, 0.3 * in.limits.max_linear_velocity.minCoeff());
      }
      PoseTrajectory t;
      if (plan_pose(in, t) == Result::Finished) p.push_back(in);
    }
  }
  return p;
}

void BM_PlanPose(benchmark::State& state, Kind kind) {
  const auto& inputs = pool(kind);
  PoseTrajectory t;
  std::size_t i = 0;
  for (auto _ : state) {
    const Result r = plan_pose(inputs[i], t);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(t);
    if (++i == inputs.size()) i = 0;
  }
}
BENCHMARK_CAPTURE(BM_PlanPose, rest_to_rest, Kind::RestToRest);
BENCHMARK_CAPTURE(BM_PlanPose, any_twist, Kind::AnyTwist);

// Per-call latency of plan_pose (mean / p99 / max of per-input medians).
void BM_PlanPoseLatency(benchmark::State& state, Kind kind) {
  const auto& inputs = pool(kind);
  PoseTrajectory t;
  latency_counters(state, 1024, 5, [&](std::size_t i) {
    const Result r = plan_pose(inputs[i], t);
    benchmark::DoNotOptimize(r);
  });
}
BENCHMARK_CAPTURE(BM_PlanPoseLatency, rest_to_rest, Kind::RestToRest)->Iterations(1);
BENCHMARK_CAPTURE(BM_PlanPoseLatency, any_twist, Kind::AnyTwist)->Iterations(1);

void BM_PoseAtTime(benchmark::State& state) {
  PoseTrajectory t;
  if (plan_pose(pool(Kind::AnyTwist)[0], t) != Result::Finished) state.SkipWithError("no plan");
  double s = 0;
  const double dt = t.duration() / 997;
  for (auto _ : state) {
    const PoseState st = t.at_time(s);
    benchmark::DoNotOptimize(st);
    s = s + dt > t.duration() ? 0 : s + dt;
  }
}
BENCHMARK(BM_PoseAtTime);

// Steady state: the output fed back, the target unchanged: one sample of the chart.
void BM_PoseOnlineSteadyUpdate(benchmark::State& state) {
  PoseInput in = pool(Kind::RestToRest)[0];
  in.target_pose.position.array() += 100.0;  // far away: the motion lasts the whole benchmark
  PoseOnlineGenerator gen(1e-6);
  PoseOutput out;
  steady_updates(state, gen, in, out);
}
BENCHMARK(BM_PoseOnlineSteadyUpdate);

// Re-planning every cycle: a new target pose each update, from the state reached.
void BM_PoseOnlineReplanUpdate(benchmark::State& state) {
  const auto& inputs = pool(Kind::RestToRest);
  PoseInput in = inputs[0];
  PoseOnlineGenerator gen(0.001);
  PoseOutput out;
  std::size_t i = 0;
  for (auto _ : state) {
    in.target_pose = inputs[i].target_pose;
    in.limits = inputs[i].limits;
    const Result r = gen.update(in, out);
    benchmark::DoNotOptimize(r);
    out.pass_to_input(in);
    if (++i == inputs.size()) i = 0;
  }
}
BENCHMARK(BM_PoseOnlineReplanUpdate);

}  // namespace
}  // namespace softmotion::bench

BENCHMARK_MAIN();
