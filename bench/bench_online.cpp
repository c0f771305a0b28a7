// softmotion benchmarks — the online generator (issue "online generator" targets):
// a steady-state update (no re-plan), one after the end and a re-planning update,
// 7 axes, against calculate() on the same inputs.
#include "bench_common.hpp"
#include "softmotion/online/online_generator.hpp"
#include "support/random_inputs.hpp"

namespace softmotion::bench {
namespace {

const std::vector<Input<7>>& pool() {
  static std::vector<Input<7>> p;
  if (p.empty()) {
    testing::Rng rng(kSeed + 300);
    Trajectory<7> t;
    while (p.size() < kPoolSize) {
      Input<7> in = testing::random_input<7>(rng, 7, testing::ProblemFamily::General);
      if (calculate(in, t) == Result::Finished) p.push_back(in);
    }
  }
  return p;
}

// Steady state: the input is unchanged (the output fed back), so update() only
// evaluates the stored trajectory one period further.
void BM_OnlineSteadyUpdate7(benchmark::State& state) {
  Input<7> in = pool()[0];
  in.target_position.array() += 1000.0;  // far away: the motion lasts the whole benchmark
  OnlineGenerator<7> gen(1e-9);
  Output<7> out;
  steady_updates(state, gen, in, out);
}
BENCHMARK(BM_OnlineSteadyUpdate7);

// After the end: the targets move (a != 0, some of them unholdable) and the motion
// has finished, so update() evaluates each axis's motion after the end
// (docs/online.md "After the end"), computed once when the axis got there.
void BM_OnlineAfterTheEndUpdate7(benchmark::State& state) {
  testing::Rng rng(kSeed + 301);
  Input<7> in = pool()[0];
  for (int i = 0; i < 7; ++i) {
    const State t = testing::random_moving_target(rng, detail::axis_problem(in, i).limits, i % 2 == 0);
    in.target_velocity[i] = t.velocity;
    in.target_acceleration[i] = t.acceleration;
  }
  OnlineGenerator<7> gen(0.001);
  Output<7> out;
  for (int k = 0; k < 100000 && gen.update(in, out) == Result::Working; ++k) out.pass_to_input(in);
  out.pass_to_input(in);
  if (gen.update(in, out) != Result::Finished) state.SkipWithError("not finished");
  for (auto _ : state) {
    const Result r = gen.update(in, out);
    benchmark::DoNotOptimize(r);
    out.pass_to_input(in);
    benchmark::DoNotOptimize(in);
  }
}
BENCHMARK(BM_OnlineAfterTheEndUpdate7);

// Re-planning every cycle: a new target each update.
void BM_OnlineReplanUpdate7(benchmark::State& state) {
  const auto& inputs = pool();
  OnlineGenerator<7> gen(0.001);
  Output<7> out;
  std::size_t i = 0;
  for (auto _ : state) {
    const Result r = gen.update(inputs[i], out);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(out.new_position);
    if (++i == inputs.size()) i = 0;
  }
}
BENCHMARK(BM_OnlineReplanUpdate7);

// The same inputs through calculate() alone, for the comparison.
void BM_Calculate7(benchmark::State& state) {
  const auto& inputs = pool();
  Trajectory<7> t;
  std::size_t i = 0;
  for (auto _ : state) {
    const Result r = calculate(inputs[i], t);
    benchmark::DoNotOptimize(r);
    benchmark::DoNotOptimize(t);
    if (++i == inputs.size()) i = 0;
  }
}
BENCHMARK(BM_Calculate7);

}  // namespace
}  // namespace softmotion::bench

BENCHMARK_MAIN();
