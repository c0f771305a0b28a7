// softmotion — the hot paths allocate nothing (STYLE.md §3.4, §3.6): this test
// binary replaces the global operator new and counts the allocations made while
// the library plans motions for a fixed axis count.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "softmotion/softmotion.hpp"
#include "support/pose_checks.hpp"
#include "support/random_inputs.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace softmotion::testing {
namespace {

struct Counting {
  Counting() {
    g_allocations = 0;
    g_counting = true;
  }
  ~Counting() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

TEST(AllocationTest, OneAxisSolverAllocatesNothing) {
  Rng rng(test_seed() + 700);
  std::vector<AxisProblem> problems;
  for (int i = 0; i < 2000; ++i) problems.push_back(random_problem(rng, ProblemFamily::General));
  Profile profile;
  DurationSet ds;
  long solved = 0;
  Counting c;
  for (const AxisProblem& p : problems) {
    solved += solve_min_time(p, profile, &ds) == Result::Finished;
    solved += solve_for_duration(p, ds.t_min * 1.5 + 0.1, profile) == Result::Finished;
    solved += solve_velocity(p.current, p.target.velocity, p.target.acceleration, p.limits, profile) ==
              Result::Finished;
  }
  EXPECT_EQ(c.count(), 0);
  EXPECT_GT(solved, 4000);
}

template <int N>
void no_allocation_in_calculate(Synchronization mode) {
  Rng rng(test_seed() + 701 + static_cast<std::uint64_t>(mode));
  std::vector<Input<N>> inputs;
  for (int i = 0; i < 300; ++i) {
    Input<N> in = random_input<N>(rng, N, ProblemFamily::General);
    in.synchronization = mode;
    inputs.push_back(in);
  }
  Trajectory<N> t;
  long ok = 0;
  Counting c;
  for (const Input<N>& in : inputs) ok += calculate(in, t) == Result::Finished;
  EXPECT_EQ(c.count(), 0) << "mode " << static_cast<int>(mode);
  EXPECT_GT(ok, 250);
}

TEST(AllocationTest, CalculateAllocatesNothingForAFixedAxisCount) {
  for (Synchronization m : {Synchronization::Time, Synchronization::TimeIfNecessary, Synchronization::Phase,
                            Synchronization::None}) {
    no_allocation_in_calculate<7>(m);
    no_allocation_in_calculate<3>(m);
  }
}

TEST(AllocationTest, DynamicTrajectoryAllocatesOnlyWhenResized) {
  Rng rng(test_seed() + 710);
  Input<Dynamic> in = random_input<Dynamic>(rng, 6, ProblemFamily::General);
  Trajectory<Dynamic> t(6);
  {
    Counting c;
    ASSERT_EQ(calculate(in, t), Result::Finished);
    EXPECT_EQ(c.count(), 0);
  }
  Input<Dynamic> bigger = random_input<Dynamic>(rng, 7, ProblemFamily::General);
  Counting c;
  ASSERT_EQ(calculate(bigger, t), Result::Finished);
  EXPECT_GT(c.count(), 0);  // resized from 6 to 7 axes
  EXPECT_EQ(t.axes(), 7);
}

TEST(AllocationTest, OnlineUpdatesAllocateNothingAfterTheEndEither) {
  // Moving targets, holdable or not: the motion after the end (settle_acceleration,
  // docs/online.md "After the end") is computed and followed without allocating.
  Rng rng(test_seed() + 711);
  std::vector<Input<3>> inputs;
  for (int k = 0; k < 100; ++k) {
    Input<3> in = random_input<3>(rng, 3, ProblemFamily::General);
    for (int i = 0; i < 3; ++i) {
      const State t = random_moving_target(rng, detail::axis_problem(in, i).limits, rng.chance(0.5));
      in.target_velocity[i] = t.velocity;
      in.target_acceleration[i] = t.acceleration;
    }
    in.synchronization = k % 2 ? Synchronization::None : Synchronization::Time;
    inputs.push_back(in);
  }
  OnlineGenerator<3> gen(0.01);
  Output<3> out;
  long finished = 0;
  Counting c;
  for (Input<3> in : inputs) {
    for (int s = 0; s < 3000; ++s) {
      finished += gen.update(in, out) == Result::Finished;
      out.pass_to_input(in);
    }
  }
  EXPECT_EQ(c.count(), 0);
  EXPECT_GT(finished, 100000);
}

TEST(AllocationTest, PosePlanningAndOnlinePoseUpdatesAllocateNothing) {
  Rng rng(test_seed() + 720);
  std::vector<PoseInput> inputs;
  for (int i = 0; i < 300; ++i) {
    PoseInput in;
    in.limits = random_pose_limits(rng, rng.chance(0.3));
    in.current_pose = Pose{random_vector(rng, -1, 1), random_quaternion(rng)};
    in.target_pose = Pose{random_vector(rng, -1, 1), random_quaternion(rng)};
    if (i % 2) {  // a general start: the rotation-vector formulation
      in.current_twist.angular = random_in_ball(rng, in.limits.max_angular_velocity);
      in.current_twist_rate.angular = random_in_ball(rng, 0.5 * in.limits.max_angular_acceleration);
    }
    if (i % 3 == 0) in.control_interface = ControlInterface::Velocity;
    in.target_twist.angular = random_in_ball(rng, in.limits.max_angular_velocity);
    inputs.push_back(in);
  }
  PoseTrajectory t;
  PoseOnlineGenerator gen(0.01);
  PoseOutput out;
  long ok = 0;
  {
    Counting c;
    for (const PoseInput& in : inputs) ok += plan_pose(in, t) == Result::Finished;
    EXPECT_EQ(c.count(), 0);
  }
  EXPECT_EQ(ok, 300);
  // Online: a new target (pose or twist) and limits every 7 cycles, the output fed back.
  PoseInput in = inputs[0];
  long cycles = 0;
  Counting c;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const PoseInput& next = inputs[k];
    in.target_pose = next.target_pose;
    in.target_twist = next.target_twist;
    in.control_interface = next.control_interface;
    in.limits = next.limits;  // new limits too (within them, or braking into them)
    for (int s = 0; s < 7; ++s) {
      cycles += succeeded(gen.update(in, out));
      out.pass_to_input(in);
    }
  }
  EXPECT_EQ(c.count(), 0);
  EXPECT_EQ(cycles, 7 * 300);
}

}  // namespace
}  // namespace softmotion::testing
