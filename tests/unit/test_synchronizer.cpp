// softmotion — sync/synchronizer.hpp and sync/trajectory.hpp: hand-checked N-axis cases.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "softmotion/softmotion.hpp"
#include "support/random_inputs.hpp"
#include "support/random_problems.hpp"
#include "support/reference.hpp"

namespace softmotion {
namespace {

// The paper's three axes (§IV-C) and linear limits: 0.9 m/s³, 0.3 m/s², 0.15 m/s.
Input<3> paper_axes() {
  Input<3> in;
  in.max_velocity.setConstant(0.15);
  in.max_acceleration.setConstant(0.3);
  in.max_jerk.setConstant(0.9);
  return in;
}

// For data make_line refuses as a line: calculate() answers Finished or (beyond the
// range) ErrorOutOfRange, and a Finished answer is not phase-synchronised and ends
// axes [first, last) on their targets within their position tolerances.
template <int N>
void expect_time_synchronised_on_targets(const Input<N>& in, int first, int last) {
  Trajectory<N> t;
  const Result r = calculate(in, t);
  ASSERT_TRUE(r == Result::Finished || r == Result::ErrorOutOfRange) << to_string(r);
  if (r != Result::Finished) return;
  EXPECT_NE(t.synchronization(), Synchronization::Phase);
  for (int i = first; i < last; ++i) {
    const double p0 = in.current_position[i], pf = in.target_position[i];
    EXPECT_NEAR(t.profile(i).end_state().position, pf,
                tolerance::scaled(tolerance::kPosition, std::fmax(std::fabs(p0), std::fabs(pf))))
        << "axis " << i;
  }
}

TEST(SynchronizerTest, PaperPointToPointMovesLast1833Milliseconds) {
  Input<3> in = paper_axes();
  in.target_position << 0.15, 0.15, 0.15;
  Trajectory<3> t;
  for (Synchronization s : {Synchronization::Time, Synchronization::Phase, Synchronization::None}) {
    in.synchronization = s;
    ASSERT_EQ(calculate(in, t), Result::Finished);
    EXPECT_NEAR(t.duration(), 11.0 / 6.0, 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(t.independent_min_durations()[i], 11.0 / 6.0, 1e-12);
  }
}

TEST(SynchronizerTest, TimeSynchronisationStretchesTheShorterAxes) {
  Input<3> in = paper_axes();
  in.target_position << 0.3, 0.05, -0.1;
  Trajectory<3> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  const double slowest = t.independent_min_durations().maxCoeff();
  EXPECT_DOUBLE_EQ(t.duration(), slowest);
  Vector<3> p, v, a, j;
  t.at_time(t.duration(), p, v, a, j);
  EXPECT_NEAR((p - in.target_position).norm(), 0, 1e-12);
  EXPECT_NEAR(v.norm(), 0, 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.profile(i).duration(), t.duration(), 1e-12) << i;
    AxisProblem ap{{0, 0, 0}, {in.target_position[i], 0, 0}, AxisLimits::symmetric(0.15, 0.3, 0.9)};
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), ap)) << i;
  }
  // Rest-to-rest axes are stretched by time scaling: lower peak jerk on the shorter moves.
  EXPECT_LT(std::fabs(t.profile(1).phase(0).jerk), 0.9);
}

TEST(SynchronizerTest, BlockedIntervalsPushTheCommonDurationLater) {
  // Paper §IV-C transition: X starts and ends at v_max (optimum 5/6 s, blocked from
  // 1.051 s until T_stop = 5/3 s); a Y axis needing 1.2 s forces X past its blocked interval.
  Input<2> in;
  in.max_velocity.setConstant(0.15);
  in.max_acceleration.setConstant(0.3);
  in.max_jerk.setConstant(0.9);
  in.current_velocity << 0.15, 0.0;
  in.target_position << 0.125, 0.0;
  in.target_velocity << 0.15, 0.0;
  in.minimum_duration = 1.2;
  Trajectory<2> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_NEAR(t.duration(), 5.0 / 3.0, 1e-9);
  ASSERT_EQ(t.duration_set(0).n_blocked, 1);
  EXPECT_NEAR(t.duration_set(0).blocked[0].hi, 5.0 / 3.0, 1e-9);
}

TEST(SynchronizerTest, AMovingStartAtItsRestingTargetIsBlockedAfterItsHold) {
  // X is at its target (p = 3) and moving at 7.07e-4, within the velocity tolerance
  // (1e-8 of 3.2e5): its optimum holds that state for 0 s. The hold drifts off the
  // target after 4.2e-5 s, and braking and coming back takes 0.0275 s: X's set is
  // [0, 4.2e-5] and [0.0275, inf) (fuzz_sync). Its target is at rest, yet it cannot
  // wait there. Y, rest to rest, needs 0.00986 s, inside X's gap: the common
  // duration is the gap's end. calculate() took X's set for [0, inf), chose 0.00986 s
  // and answered ErrorNoSolution when step 2 refused it.
  Input<2> in;
  in.current_position << 3, 0;
  in.current_velocity << 0.00070710678118654719, 0;
  in.target_position << 3, 3e-5;
  in.max_velocity << 320540.08882605931, 10;
  in.max_acceleration << 320540.08882605931, 10;
  in.max_jerk << 15.865646392109774, 1000;
  Profile own;
  DurationSet x_set;
  ASSERT_EQ(solve_min_time(detail::axis_problem(in, 0), own, &x_set), Result::Finished);
  EXPECT_EQ(x_set.t_min, 0.0);
  ASSERT_EQ(x_set.n_blocked, 1);
  EXPECT_NEAR(x_set.blocked[0].lo, 4.24e-5, 1e-7);
  EXPECT_NEAR(x_set.blocked[0].hi, 0.02748, 1e-5);
  for (Synchronization s : {Synchronization::Time, Synchronization::Phase}) {
    for (DurationSets sets : {DurationSets::AsNeeded, DurationSets::All}) {
      in.synchronization = s;
      in.duration_sets = sets;
      Trajectory<2> t;
      Validation v;
      ASSERT_EQ(calculate(in, t, &v), Result::Finished) << describe(v);
      EXPECT_NEAR(t.independent_min_durations()[1], 0.00986, 1e-5);
      EXPECT_EQ(t.duration(), x_set.blocked[0].hi);
      EXPECT_EQ(t.profile(0).duration(), x_set.blocked[0].hi);
      EXPECT_TRUE(testing::ProfileIsValid(t.profile(0), detail::axis_problem(in, 0)));
      // The set reported for X is its set: computed (with All, or once T was refused).
      ASSERT_EQ(t.duration_set(0).n_blocked, 1);
      EXPECT_EQ(t.has_duration_set(0), sets == DurationSets::All);
      EXPECT_EQ(t.duration_set(0).blocked[0].hi, x_set.blocked[0].hi);
    }
  }
  // Without synchronisation, a minimum duration inside the gap stretches X past it.
  in.synchronization = Synchronization::None;
  in.duration_sets = DurationSets::AsNeeded;
  in.minimum_duration = 0.01;
  Trajectory<2> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_EQ(t.profile(0).duration(), x_set.blocked[0].hi);
  EXPECT_NEAR(t.profile(1).duration(), 0.01, 1e-12);
  // Alone, X keeps its hold, and its set is not claimed to be known.
  Input<1> lone;
  testing::set_axis(lone, 0, detail::axis_problem(in, 0));
  Trajectory<1> t1;
  ASSERT_EQ(calculate(lone, t1), Result::Finished);
  EXPECT_EQ(t1.duration(), 0.0);
  EXPECT_FALSE(t1.has_duration_set(0));
}

TEST(SynchronizerTest, AStretchEndingAtTheCommonDurationDoesNotBlockIt) {
  // The long sweep (7 axes, seed 20261273516739 case 8133481): axis 3 is blocked on
  // (2.909, 16.2166) s. Its blocked stretch is computed after its brake and shifted
  // by the brake's duration, which rounds: at T = 16.2166 s, the stretch's end,
  // T - brake fell an ulp inside the stretch, so T was reported blocked again and
  // never moved, and calculate() answered ErrorNoSolution where every axis's step 2
  // succeeds (detail::blocked_stretch_kept now reports only a T strictly inside).
  const double rows[7][11] = {
      {3.1317254049917898,-0.50874951248016509,-1.1069584140381248,3.0496735427281996,0.3681965207943243,-0.48400059647018145,0.73866952509805639,-0.73866952509805639,1.5273496218338267,-1.5273496218338267,1.6954860291771361},
      {0.35651501305139988,3.851340675871799,-0.15618331306878863,1.0360924960853932,1.1066816229744796,1.0838481210829494,1.7290806453617862,-1.5214794283053492,1.8460162505099338,-1.1346999277386487,1.6741573140808024},
      {3.2821205559598319,2.6148337423975088,-1.0194783021776497,-3.6645025758928833,1.8568805139147684,0.10129100007056469,1.9823830087814409,-1.9823830087814409,0.92507656231051705,-0.92507656231051705,1.3395437901887703},
      {3.0374290399213475,-1.8262882969931411,-1.0117800418388998,-2.5989458156822955,-1.7348954051394825,0.4501584843000046,1.8202945263781387,-1.8202945263781387,0.51312779944888043,-0.51312779944888043,1.4068364923365},
      {-2.9816662416749233,0.083812230090347217,1.760154743477194,2.7294781956131962,0.040295329149698356,-0.86703587620415445,0.6583400897649101,-0.6583400897649101,1.4717725574291152,-1.4717725574291152,0.96249243486351399},
      {2.1406567874938833,-0.97548717406709695,-1.1678120019605744,0.57939519749134849,0.81545190321646932,-0.50241681756259648,1.8979707377068833,-1.8979707377068833,0.55948216132756512,-0.55948216132756512,1.7950476845829999},
      {2.1699474910135166,-2.0679905493908235,-0.94577340532365284,-0.89010807659885494,1.5377011804781762,-0.76310703420966308,1.8037729514730585,-1.8037729514730585,1.0410685268160438,-1.0410685268160438,1.7680789566732114},
  };
  Input<7> in;
  for (int i = 0; i < 7; ++i) {
    const double* x = rows[i];
    testing::set_axis(in, i, AxisProblem{{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8], x[9], x[10]}});
  }
  for (DurationSets sets : {DurationSets::AsNeeded, DurationSets::All}) {
    in.duration_sets = sets;
    Trajectory<7> t;
    Validation v;
    ASSERT_EQ(calculate(in, t, &v), Result::Finished) << describe(v);
    EXPECT_EQ(t.duration(), 16.216576274696134);
    for (int i = 0; i < 7; ++i) EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), detail::axis_problem(in, i)));
  }
}

TEST(SynchronizerTest, DurationSetsAreComputedWhenNeededOrWhenAskedFor) {
  // X of the paper's §IV-C transition (optimum 0.833 s, blocked (1.051, 5/3)); Y a
  // move whose optimum (0.852 s) is longer, so step 2 tries X first (most stretched
  // first), and that accepts the common duration at once: it never needs its set.
  Input<2> in;
  in.max_velocity.setConstant(0.15);
  in.max_acceleration.setConstant(0.3);
  in.max_jerk.setConstant(0.9);
  in.current_velocity << 0.15, 0.05;
  in.target_position << 0.125, 0.06;
  in.target_velocity << 0.15, 0.05;
  in.minimum_duration = 1.2;  // inside X's blocked interval
  Trajectory<2> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_NEAR(t.duration(), 5.0 / 3.0, 1e-9);
  // Step 2 refused 1.2 s on X: only the blocked stretch around 1.2 s was computed
  // (the rest of X's set was not needed), so its set is not reported as known.
  EXPECT_FALSE(t.has_duration_set(0));
  ASSERT_EQ(t.duration_set(0).n_blocked, 1);
  EXPECT_NEAR(t.duration_set(0).blocked[0].hi, 5.0 / 3.0, 1e-10);
  EXPECT_FALSE(t.has_duration_set(1));
  EXPECT_DOUBLE_EQ(t.duration_set(1).t_min, t.independent_min_durations()[1]);

  in.duration_sets = DurationSets::All;
  Trajectory<2> all;
  ASSERT_EQ(calculate(in, all), Result::Finished);
  EXPECT_DOUBLE_EQ(all.duration(), t.duration());
  EXPECT_TRUE(all.has_duration_set(0));
  EXPECT_TRUE(all.has_duration_set(1));
  Profile own;
  DurationSet reference;
  ASSERT_EQ(solve_min_time(detail::axis_problem(in, 1), own, &reference), Result::Finished);
  EXPECT_EQ(all.duration_set(1).n_blocked, reference.n_blocked);
  for (int b = 0; b < reference.n_blocked; ++b) {
    EXPECT_EQ(all.duration_set(1).blocked[b].lo, reference.blocked[b].lo);
    EXPECT_EQ(all.duration_set(1).blocked[b].hi, reference.blocked[b].hi);
  }

  in.duration_sets = static_cast<DurationSets>(7);
  Validation v;
  EXPECT_EQ(calculate(in, all, &v), Result::ErrorInvalidOption);
  EXPECT_EQ(v.field, Field::DurationSets);
  EXPECT_NE(describe(v).find("duration_sets"), std::string::npos) << describe(v);
}

TEST(SynchronizerTest, DynamicAndFixedAxisCountsAgree) {
  Input<3> f = paper_axes();
  f.current_velocity << 0.05, -0.1, 0.0;
  f.target_position << 0.2, -0.3, 0.1;
  Input<Dynamic> d(3);
  d.current_velocity = f.current_velocity;
  d.target_position = f.target_position;
  d.max_velocity = f.max_velocity;
  d.max_acceleration = f.max_acceleration;
  d.max_jerk = f.max_jerk;
  Trajectory<3> tf;
  Trajectory<Dynamic> td(3);
  ASSERT_EQ(calculate(f, tf), Result::Finished);
  ASSERT_EQ(calculate(d, td), Result::Finished);
  EXPECT_EQ(tf.duration(), td.duration());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(tf.profile(i).phase_count(), td.profile(i).phase_count());
}

// calculate answers a lone axis in one pass (detail::lone_axis_lane); a per-axis
// control interface sends the same input down the general path. Both must give
// the same trajectory, bit for bit, for every kind of problem, both interfaces,
// the three modes the lane takes, and minimum durations on either side of the
// optimum; and the same code and report for inputs the lane hands back.
TEST(SynchronizerTest, OneAxisLaneAnswersExactlyAsTheGeneralPath) {
  const std::uint64_t seed = testing::test_seed();
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  testing::Rng rng(seed);
  const testing::ProblemFamily families[] = {
      testing::ProblemFamily::RestToRest, testing::ProblemFamily::General,    testing::ProblemFamily::Asymmetric,
      testing::ProblemFamily::BrakeStart, testing::ProblemFamily::Edge,       testing::ProblemFamily::WideLimits,
      testing::ProblemFamily::LongDuration};
  const Synchronization modes[] = {Synchronization::Time, Synchronization::TimeIfNecessary, Synchronization::None};
  Trajectory<1> lane, general;
  Trajectory<Dynamic> lane_dynamic(1);
  long compared = 0, finished = 0, lane_answered = 0;
  for (testing::ProblemFamily family : families) {
    for (int k = 0; k < 3000; ++k) {
      const AxisProblem p = testing::random_problem(rng, family);
      Input<1> in;
      testing::set_axis(in, 0, p);
      in.control_interface = rng.chance(0.3) ? ControlInterface::Velocity : ControlInterface::Position;
      in.synchronization = modes[rng.integer(0, 2)];
      if (rng.chance(0.2)) in.minimum_duration = rng.uniform(0, 5);
      Input<1> via_general = in;
      via_general.per_axis_control_interface = std::array<ControlInterface, 1>{in.control_interface};
      Input<Dynamic> in_dynamic(1);
      testing::set_axis(in_dynamic, 0, p);
      in_dynamic.control_interface = in.control_interface;
      in_dynamic.synchronization = in.synchronization;
      in_dynamic.minimum_duration = in.minimum_duration;
      Validation report_lane, report_general;
      const Result r = calculate(in, lane, &report_lane);
      ASSERT_EQ(r, calculate(via_general, general, &report_general)) << testing::describe_problem(p);
      ASSERT_EQ(r, calculate(in_dynamic, lane_dynamic)) << testing::describe_problem(p);
      ++compared;
      Trajectory<1> direct;  // the lane itself answered this input (else the comparison proves nothing)
      const bool answered = detail::lone_axis_lane(in, direct);
      lane_answered += answered;
      if (answered) {
        ASSERT_EQ(r, Result::Finished);
      }
      if (r != Result::Finished) {
        EXPECT_EQ(report_lane.field, report_general.field) << testing::describe_problem(p);
        EXPECT_EQ(report_lane.axis, report_general.axis) << testing::describe_problem(p);
        continue;
      }
      ++finished;
      {
        const Trajectory<1>* t = &general;
        ASSERT_EQ(lane.duration(), t->duration()) << testing::describe_problem(p);
        ASSERT_EQ(lane.independent_min_durations()[0], t->independent_min_durations()[0]);
        ASSERT_EQ(lane.synchronization(), t->synchronization());
        ASSERT_EQ(lane.has_duration_set(0), t->has_duration_set(0));
        ASSERT_EQ(lane.duration_set(0).t_min, t->duration_set(0).t_min);
        ASSERT_EQ(lane.duration_set(0).n_blocked, t->duration_set(0).n_blocked);
        const Profile& a = lane.profile(0);
        const Profile& b = t->profile(0);
        ASSERT_EQ(a.phase_count(), b.phase_count()) << testing::describe_problem(p);
        ASSERT_EQ(a.brake_phase_count(), b.brake_phase_count());
        for (int i = 0; i <= a.phase_count(); ++i) {
          ASSERT_EQ(a.phase_start_state(i).position, b.phase_start_state(i).position) << testing::describe_problem(p);
          ASSERT_EQ(a.phase_start_state(i).velocity, b.phase_start_state(i).velocity);
          ASSERT_EQ(a.phase_start_state(i).acceleration, b.phase_start_state(i).acceleration);
          if (i < a.phase_count()) {
            ASSERT_EQ(a.phase(i).duration, b.phase(i).duration);
            ASSERT_EQ(a.phase(i).jerk, b.phase(i).jerk);
          }
        }
      }
      ASSERT_EQ(lane.duration(), lane_dynamic.duration());
      ASSERT_EQ(lane.profile(0).phase_count(), lane_dynamic.profile(0).phase_count());
    }
  }
  std::printf("%ld inputs compared, %ld finished, %ld by the lane\n", compared, finished, lane_answered);
  EXPECT_GT(lane_answered, finished * 3 / 4);

  // Inputs the lane hands back: the general path's report, field and axis 0.
  Input<1> bad;
  bad.max_velocity[0] = 1;
  bad.max_acceleration[0] = 1;
  bad.max_jerk[0] = 1;
  bad.current_velocity[0] = std::numeric_limits<double>::quiet_NaN();
  Validation v;
  EXPECT_EQ(calculate(bad, lane, &v), Result::ErrorNotFinite);
  EXPECT_EQ(v.field, Field::CurrentVelocity);
  EXPECT_EQ(v.axis, 0);
  bad.current_velocity[0] = 0;
  bad.target_velocity[0] = 2;
  EXPECT_EQ(calculate(bad, lane, &v), Result::ErrorTargetOutsideLimits);
  EXPECT_EQ(v.field, Field::TargetVelocity);
  bad.target_velocity[0] = 0;
  bad.min_velocity = Vector<1>::Constant(0.0);
  bad.target_position[0] = -1;
  EXPECT_EQ(calculate(bad, lane, &v), Result::ErrorPositionUnreachable);
  bad.target_position[0] = 1;
  bad.minimum_duration = 1e7;
  EXPECT_EQ(calculate(bad, lane, &v), Result::ErrorInvalidDuration);
  EXPECT_EQ(v.field, Field::MinimumDuration);
}

// A straight line moves every axis with u_i times the line's jerk: an axis with a
// tiny share (u_1 = 5.8e-13 here) still bounds the line, or a line jerk of 1e12
// gives it 0.58 against its limit of 0.35 (fuzz_pose, rotation coordinates of a
// 1 km segment; beyond the supported range, where the answer must still be valid).
TEST(SynchronizerTest, PhaseLineRespectsTheLimitsOfAnAxisWithATinyShare) {
  Input<2> in;
  in.synchronization = Synchronization::Phase;
  in.target_position << 1000.0, 5.8e-10;
  in.max_velocity << 1e3, 0.35;
  in.max_acceleration << 1e4, 0.35;
  in.max_jerk << 1e12, 0.35;
  Trajectory<2> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_EQ(t.synchronization(), Synchronization::Phase);
  for (int i = 0; i < 2; ++i) {
    const Profile& p = t.profile(i);
    for (int k = 0; k < p.phase_count(); ++k) {
      EXPECT_LE(std::fabs(p.phase(k).jerk), in.max_jerk[i] * (1 + 1e-9)) << "axis " << i << " phase " << k;
    }
  }
}

TEST(SynchronizerTest, PhaseFallsBackToTimeOnNonCollinearDataAndSaysSo) {
  Input<3> in = paper_axes();
  in.synchronization = Synchronization::Phase;
  in.target_position << 0.2, 0.1, 0.0;
  Trajectory<3> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_EQ(t.synchronization(), Synchronization::Phase);
  in.current_velocity << 0.0, 0.05, 0.0;  // not along the displacement
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_EQ(t.synchronization(), Synchronization::Time);
}

TEST(SynchronizerTest, NormLimitsOnACurveAreEnforcedPerAxisConservatively) {
  Input<3> in = paper_axes();
  in.synchronization = Synchronization::Phase;
  in.norm_limits = NormLimits{0.15, 0.3, 0.9};
  in.target_position << 0.2, 0.1, 0.05;
  in.target_velocity << 0.0, 0.02, 0.0;  // not a line
  Trajectory<3> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_TRUE(t.norm_limits_per_axis());
  Vector<3> p, v, a, j;
  for (int k = 0; k <= 400; ++k) {
    t.at_time(t.duration() * k / 400.0, p, v, a, j);
    EXPECT_LE(v.norm(), 0.15 * (1 + 1e-12));
    EXPECT_LE(a.norm(), 0.3 * (1 + 1e-12));
    EXPECT_LE(j.norm(), 0.9 * (1 + 1e-12));
  }
}

TEST(SynchronizerTest, DiscreteDurationIsTheNextMultipleOfTheControlPeriod) {
  Input<3> in = paper_axes();
  in.target_position << 0.15, 0.0, 0.0;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.01;
  Trajectory<3> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_NEAR(t.duration(), 1.84, 1e-12);  // 11/6 s rounded up to 10 ms
}

TEST(SynchronizerTest, NoneLetsEveryAxisFinishOnItsOwn) {
  Input<3> in = paper_axes();
  in.synchronization = Synchronization::None;
  in.target_position << 0.15, 0.05, 0.0;
  Trajectory<3> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_NEAR(t.profile(0).duration(), 11.0 / 6.0, 1e-12);
  EXPECT_LT(t.profile(1).duration(), t.profile(0).duration());
  Vector<3> p;
  t.at_time(t.duration(), p);
  EXPECT_NEAR(p[1], 0.05, 1e-12);  // holds its target after finishing
}

TEST(SynchronizerTest, TrajectoryExtremaAndFirstTimeAtPosition) {
  Input<2> in;
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(1);
  in.current_velocity << -0.5, 0;  // axis 0 first moves back, then to +1
  in.target_position << 1, 0.5;
  Trajectory<2> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  const PositionExtrema e = t.position_extrema(0);
  EXPECT_LT(e.min_position, 0);
  EXPECT_GT(e.min_time, 0);
  EXPECT_NEAR(e.max_position, 1, 1e-12);
  const auto when = t.first_time_at_position(1, 0.25);
  ASSERT_TRUE(when.has_value());
  Vector<2> p;
  t.at_time(*when, p);
  EXPECT_NEAR(p[1], 0.25, 1e-12);
}

TEST(SynchronizerTest, ValidationNamesTheFieldAndTheAxis) {
  Input<Dynamic> in(3);
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(1);
  Trajectory<Dynamic> t(3);
  EXPECT_EQ(calculate(in, t), Result::Finished);

  Input<Dynamic> bad = in;
  bad.max_jerk.resize(2);
  Validation v = validate(bad);
  EXPECT_EQ(v.code, Result::ErrorSizeMismatch);
  EXPECT_EQ(v.field, Field::MaxJerk);
  EXPECT_NE(describe(v).find("max_jerk has 2 entries, expected 3"), std::string::npos) << describe(v);

  bad = in;
  bad.max_acceleration[2] = 0;
  v = validate(bad);
  EXPECT_EQ(v.code, Result::ErrorInvalidLimit);
  EXPECT_EQ(v.axis, 2);
  EXPECT_EQ(calculate(bad, t), Result::ErrorInvalidLimit);

  bad = in;
  bad.minimum_duration = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validate(bad).code, Result::ErrorInvalidDuration);
  bad.minimum_duration = 2e6;
  EXPECT_EQ(validate(bad).field, Field::MinimumDuration);

  bad = in;
  bad.duration_discretization = DurationDiscretization::Discrete;  // control_period 0
  EXPECT_EQ(validate(bad).code, Result::ErrorInvalidControlPeriod);

  bad = in;
  bad.norm_limits = NormLimits{1, -1, 1};
  v = validate(bad);
  EXPECT_EQ(v.code, Result::ErrorInvalidLimit);
  EXPECT_EQ(v.field, Field::NormMaxAcceleration);

  bad = in;
  bad.synchronization = static_cast<Synchronization>(9);
  EXPECT_EQ(validate(bad).code, Result::ErrorInvalidOption);

  bad = in;
  bad.per_axis_control_interface = std::vector<ControlInterface>{ControlInterface::Position};
  EXPECT_EQ(validate(bad).code, Result::ErrorSizeMismatch);

  bad = in;
  bad.target_velocity[1] = 2;
  v = validate(bad);
  EXPECT_EQ(v.code, Result::ErrorTargetOutsideLimits);
  EXPECT_EQ(v.axis, 1);
}

TEST(SynchronizerTest, ForwardOnlyAxesWithBoundedSetsCanHaveNoCommonDuration) {
  // Axis 0 moves forward at 1 m/s and must pass 1.2 m at 0.5 m/s: stopping (1 m)
  // and accelerating again (0.35 m) needs more room, so it cannot wait and takes
  // only durations near its optimum; axis 1 needs far longer.
  Input<2> in;
  in.max_velocity << 1, 1;
  in.min_velocity = Vector<2>(0, -1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(1);
  in.current_velocity << 1, 0;
  in.target_position << 1.2, 20;
  in.target_velocity << 0.5, 0;
  Trajectory<2> t;
  Validation d;
  EXPECT_EQ(calculate(in, t, &d), Result::ErrorNoCommonDuration);
}

TEST(SynchronizerTest, ALineStretchedPastTheLongestSupportedDurationHasNoCommonDuration) {
  // fuzz_sync crash-5788dc5c…: a phase-synchronised line whose norm limits (|v| and
  // |j| at 1e-3) make its optimum 6839207.8592 s; the control period of 1e-4 s makes
  // that 6839207.8593 s, a stretch of 8e-5 s (1.2e-11 of it, so within 1e-9 T).
  // No axis is stretched beyond tolerance::kMaxDuration (docs/errors.md): the answer
  // is ErrorNoCommonDuration naming the duration, as for time synchronisation, not
  // step 2's refusal of the stretch reported as ErrorOutOfRange.
  Input<6> in;
  in.synchronization = Synchronization::Phase;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.0001;
  in.norm_limits = NormLimits{0.001, 10.556729942333291, 0.001};
  in.current_position << 0, 1, 2, 3, 4, 5;
  in.current_velocity << -0.0, -0.0018483728495273333, -0.0, -0.0, -0.0, -0.0016744083460424077;
  in.current_acceleration << 0, 0.1594437936636918, 0, 0, 0, 0.14443731896593254;
  in.target_position = in.current_position;
  in.max_velocity << 0.023554613906414654, 0.017456854689980372, 0.023554613906414654, 0.023554613906414654,
      0.023554613906414654, 0.01581385660151163;
  in.max_acceleration << 0.48123027439974203, 0.35665059108983688, 0.48123027439974203, 0.48123027439974203,
      0.48123027439974203, 0.3230834766343228;
  in.max_jerk << 231.58257699885104, 171.63106181499242, 231.58257699885104, 231.58257699885104,
      231.58257699885104, 155.4775501147578;
  in.min_velocity = Vector<6>(-in.max_velocity);
  in.min_acceleration = Vector<6>(-in.max_acceleration);
  Trajectory<6> t;
  Validation d;
  EXPECT_EQ(calculate(in, t, &d), Result::ErrorNoCommonDuration) << describe(d);
  EXPECT_EQ(d.field, Field::Duration);
  EXPECT_GT(d.value, tolerance::kMaxDuration);
}

TEST(SynchronizerTest, ALineThatCannotLastTheMinimumDurationFallsBackToTime) {
  // A phase-synchronised line braking from a = 1995 (a_max = 177.6) to rest, at a
  // minimum duration of 1e6 s, far beyond the supported 1e4 s: step 2 cannot
  // stretch the line that long within the tolerances. There is then no straight
  // line, and the axes are synchronised in time, each valid (or, beyond the range,
  // ErrorOutOfRange naming the duration).
  Input<2> in;
  in.synchronization = Synchronization::Phase;
  in.minimum_duration = 1e6;
  in.current_position << 1e-15, 1.0000000000000011;
  in.current_velocity << 7.0710678118654763e-16, 7.0710678118654763e-16;
  in.current_acceleration << 1995.2623149688768, 1995.2623149688768;
  in.target_position << -0.1776171929290892, 0.82238280707091094;
  in.max_velocity << 177.61719292909004, 177.61719292909004;
  in.max_acceleration << 177.61719292909004, 177.61719292909004;
  in.max_jerk << 11206.887238456475, 11206.887238456475;
  Trajectory<2> t;
  Validation d;
  const Result r = calculate(in, t, &d);
  if (r == Result::ErrorOutOfRange) {
    EXPECT_EQ(d.field, Field::Duration);
    EXPECT_GE(d.value, 1e6);
    EXPECT_NE(describe(d).find("duration = "), std::string::npos) << describe(d);
    return;
  }
  ASSERT_EQ(r, Result::Finished) << describe(d);
  EXPECT_EQ(t.synchronization(), Synchronization::Time);
  EXPECT_GE(t.duration(), 1e6);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), detail::axis_problem(in, i))) << "axis " << i;
  }
}

// Fuzzing (fuzz_sync crash-80d0f0e1…): seven collinear axes whose line holds a_max =
// 100 from v = 1e-7 to (v_f, a_f) = (50, a_max): the optimum lasts 0.499999999 s and
// the line's set is blocked from there to 4.500000003 s (any longer motion must give
// up acceleration early and overshoots D). With a period of 1 ms the multiple 0.5 s,
// 1e-9 s past the optimum, was accepted as within rounding of it (1e-9 relative),
// but an optimum is kept for T only within 1e-7 periods (1e-10 s): step 2 was asked
// for 0.5 s and refused it, and calculate() answered ErrorNoSolution. accepts() now
// takes the same band, and the first common multiple is 4.501 s.
TEST(SynchronizerTest, ADiscreteDurationPastTheOptimumByMoreThanItsBandIsNotTheOptimum) {
  Input<7> in;
  in.synchronization = Synchronization::Phase;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.001;
  in.current_position << 95390.941134677676, 95391.941134677676, 95392.941134677676, 95393.941134677676,
      95394.941134677676, 95395.941134677676, 95396.941134677676;
  in.current_velocity << -3.9041793539085712e-08, -3.9366848166720531e-08, -3.9366848166720531e-08,
      -3.9366848166720531e-08, 2.8919074648404905e-08, 3.7953004365990321e-08, -3.9366848166720531e-08;
  in.current_acceleration << -39.04179353908571, -39.36684816672053, -39.36684816672053, -39.36684816672053,
      28.919074648404901, 37.953004365990317, -39.36684816672053;
  in.target_position << 95386.060910485292, 95387.020278656841, 95388.020278656841, 95389.020278656841,
      95398.556019008727, 95400.685260223428, 95392.020278656841;
  in.target_velocity << -19.520896769542855, -19.683424083360265, -19.683424083360265, -19.683424083360265,
      14.459537324202451, 18.976502182995159, -19.683424083360265;
  in.target_acceleration = in.current_acceleration;
  in.max_velocity << 39.04179353908571, 39.36684816672053, 39.36684816672053, 39.36684816672053,
      28.919074648404901, 37.953004365990317, 39.36684816672053;
  in.max_acceleration << 203787.1610944522, 205483.85465695462, 205483.85465695462, 205483.85465695462,
      28.919074648404901, 37.953004365990317, 205483.85465695462;
  in.max_jerk = in.max_velocity;
  in.min_velocity = -in.max_velocity;
  Vector<7> min_acceleration = -in.max_velocity;
  min_acceleration[4] = -150949.42086041754;
  min_acceleration[5] = -198103.98840943314;
  in.min_acceleration = min_acceleration;
  Trajectory<7> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_EQ(t.synchronization(), Synchronization::Phase);
  EXPECT_NEAR(t.duration(), 4.501, 1e-9);
  const DurationSet& line = t.duration_set(0);
  for (int k = 500; k < 4501; k += 100) EXPECT_FALSE(line.contains(k * 1e-3)) << k;
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(t.profile(i).duration(), t.duration(), 1e-12) << "axis " << i;
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), detail::axis_problem(in, i))) << "axis " << i;
  }
}

// Fuzzing (fuzz_sync crash-0c402719…, crash-5ca2eac4…): forward-only axes whose start
// v = 0 (or -3.9e-16), a = -0.062 (-0.17) brakes to v = 0, a = +0.062 (+0.17), within
// tol_a = 0.1 (100) of the resting target (a_max = 1e9, a_min = -1e12 scale it), and
// whose optimum is that brake alone. Its state drifts off the target after 1.7e-6 s (4.1e-5 s), and
// the next motion comes back only 1.9e-5 s (5.5e-4 s) later: the one-axis set blocks
// that stretch, but calculate() reported [t_opt, inf) as known, taking a lasting
// optimum for one that moves to a target at rest.
TEST(SynchronizerTest, ABrakeThatEndsAtARestingTargetWithinTheTolerancesDoesNotMakeItsSetKnown) {
  const AxisProblem cases[] = {
      {{-999999999997, 0, -0.062066661140918786},
       {-999999999997, 0, 0},
       {10.417451842451396, 0, 1000000000, -9647.2887981964323, 7111.4304921764769}},
      {{0, -3.9286957254014916e-16, -0.17153356342665327},
       {-2.7441622633963064e-10, 0, 0},
       {703.16755479464689, 0, 703.16755479464689, -1000000000000, 703.16755479464689}},
  };
  for (const AxisProblem& p : cases) {
    Profile own;
    DurationSet ref;
    ASSERT_EQ(solve_min_time(p, own, &ref), Result::Finished);
    ASSERT_EQ(ref.n_blocked, 1);
    for (const bool discrete : {false, true}) {  // the lone-axis lane, the general path
      Input<1> in;
      in.current_position << p.current.position;
      in.current_velocity << p.current.velocity;
      in.current_acceleration << p.current.acceleration;
      in.target_position << p.target.position;
      in.max_velocity << p.limits.max_velocity;
      in.max_acceleration << p.limits.max_acceleration;
      in.max_jerk << p.limits.max_jerk;
      in.min_velocity = Vector<1>(p.limits.min_velocity);
      in.min_acceleration = Vector<1>(p.limits.min_acceleration);
      if (discrete) {
        in.duration_discretization = DurationDiscretization::Discrete;
        in.control_period = 1e6;
      }
      Trajectory<1> t;
      ASSERT_EQ(calculate(in, t), Result::Finished) << discrete;
      if (t.has_duration_set(0)) {
        const DurationSet& got = t.duration_set(0);
        EXPECT_EQ(got.n_blocked, ref.n_blocked) << discrete;
        if (got.n_blocked == ref.n_blocked) {
          EXPECT_EQ(got.blocked[0].lo, ref.blocked[0].lo) << discrete;
          EXPECT_EQ(got.blocked[0].hi, ref.blocked[0].hi) << discrete;
        }
      }
      EXPECT_TRUE(testing::ProfileIsValid(t.profile(0), p)) << discrete;
    }
  }
}

TEST(SynchronizerTest, ATargetAtRestIsWaitedAtJustPastItsOptimum) {
  // Fuzzing (fuzz_sync crash-3bed17b0…): axis 0 stops from v = -1 at a target a
  // rounding (1.4e-13) short of its minimal stopping position; its optimum within
  // the tolerances is 0.18928627 s, the exact one 0.18928659 s. A minimum duration
  // between the two was answered ErrorNoSolution: calculate() takes every duration
  // from the optimum on for a target at rest, and step 2 refused them.
  for (const Synchronization mode : {Synchronization::Time, Synchronization::None}) {
    Input<2> in;
    in.synchronization = mode;
    in.minimum_duration = 0.1892864;
    in.current_position << 0.74509803921568629, 0;
    in.current_velocity << -0.99999999999999978, 0;
    in.current_acceleration << 1.0000000000000001e-15, 0;
    in.target_position << 0.65045490528973016, 0;
    in.max_velocity << 132.14936473037972, 1;
    in.max_acceleration << 492571.9452571813, 1;
    in.max_jerk << 111.64050044866467, 1;
    in.min_velocity = Vector<2>(-1, -1);
    Trajectory<2> t;
    ASSERT_EQ(calculate(in, t), Result::Finished);
    EXPECT_NEAR(t.profile(0).duration(), in.minimum_duration, 1e-12);
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(0), detail::axis_problem(in, 0)));
  }
}

TEST(SynchronizerTest, PhaseSynchronisedAxesFollowTheLinesStoredStates) {
  // fuzz_sync crash-5b5d1e80…, inside the supported range: the line brakes from
  // a = -29 to its limit, its ramp into a 7314.76-s cruise ends at a = 0 exactly,
  // and the axes' start accelerations are u_i times the line's only within the
  // collinearity test (the direction comes from a displacement of 5e-3 between
  // positions near 1). Each axis integrated on its own ended that ramp at 2.8e-13
  // and the cruise carried it 7.4e-6 off the target (tolerance 1e-8). The stored
  // states, which at_time evaluates, must reach every target and stay on the line.
  Input<2> in;
  in.synchronization = Synchronization::Phase;
  in.minimum_duration = 7314.8638132295719;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.001;
  in.current_position << 1.0000000000000001e-15, 1.0000000000000011;
  in.current_velocity << -0.11490904389715605, 0.11961889128500275;
  in.current_acceleration << 20.057532977076981, -20.879643370609486;
  in.target_position << -0.0035767499099377876, 1.00372335235;
  in.target_velocity << -0.17545174138067898, 0.18264308940524815;
  in.target_acceleration << 0, -0.0;
  in.max_velocity << 0.17545174138067901, 0.18264308940524815;
  in.max_acceleration << 6.9276680861291364, 7.2116166626095621;
  in.max_jerk << 692.76680861291356, 721.16166626095628;
  in.min_velocity = Vector<2>(-0.17545174138067898, -0.18264308940524818);
  in.min_acceleration = Vector<2>(-6.9276680861291364, -7.2116166626095621);
  Trajectory<2> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  ASSERT_EQ(t.synchronization(), Synchronization::Phase);
  for (int i = 0; i < 2; ++i) {
    const State& e = t.profile(i).end_state();
    EXPECT_NEAR(e.position, in.target_position[i], tolerance::scaled(tolerance::kPosition, 1.0)) << "axis " << i;
    EXPECT_NEAR(e.velocity, in.target_velocity[i], tolerance::kVelocity) << "axis " << i;
    EXPECT_NEAR(e.acceleration, 0.0, tolerance::kAcceleration) << "axis " << i;
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), detail::axis_problem(in, i))) << "axis " << i;
  }
  // On the line: the displacement from the start parallel to the target's.
  const Vector<2> d = in.target_position - in.current_position;
  for (int k = 0; k <= 64; ++k) {
    Vector<2> p, v, a, j;
    t.at_time(t.duration() * k / 64, p, v, a, j);
    const Vector<2> x = p - in.current_position;
    EXPECT_LE(std::fabs(x[0] * d[1] - x[1] * d[0]) / d.norm(), 1e-10) << "t = " << t.duration() * k / 64;
  }
}

TEST(SynchronizerTest, ALineIsNotTakenAlongADisplacementOffItByMoreThanItsAxesRounding) {
  // fuzz_sync crash-2df26ee5…: axis 0 at p = 1e10 (beyond the supported range)
  // moves at -4e5, axes 1, 4 and 5 (near 0, inside it) move -2.6e-3. The direction
  // comes from the velocity (the displacement is 2558 against positions of 2e10),
  // and the collinearity test allowed the displacement 1e-12 of all the positions
  // together, 0.02, off it: axis 1 followed the line and ended at +1.02e-3 instead
  // of -2.56e-3 (tolerance 1e-8). Whatever it answers, no axis may end off its
  // target.
  Input<6> in;
  in.synchronization = Synchronization::Phase;
  in.minimum_duration = 9906.9077592126341;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.0040000000000000001;
  in.current_position << 10000000000, 0, 0, 0, 0, 0;
  in.current_velocity << -401009.71194118378, 0.15987073749948352, 0, 0, 0, 0.15992691826604832;
  in.current_acceleration.setZero();
  in.target_position << 9999997442.3380814, -0.00255766191860753, 1.0000000000000001e-15, 1.0000000000000001e-15,
      -0.00255766191860753, -0.00255766191860753;
  in.target_velocity.setZero();
  in.target_acceleration.setZero();
  in.max_velocity << 507094.480888866, 0.15987073749948352, 0.15992691826604832, 0.5764800915198548,
      0.5764800915198548, 0.15992691826604832;
  in.max_acceleration << 100846810.03511645, 0.15992691826604832, 0.15992691826604832, 0.5764800915198548,
      0.5764800915198548, 0.15992691826604832;
  in.max_jerk << 1000, 0.15992691826604832, 0.15992691826604832, 0.5764800915198548, 0.5764800915198548,
      0.15992691826604832;
  Vector<6> vmin, amin;
  vmin << -507094.480888866, -0.15987073749948352, -0.15992691826604832, -0.5764800915198548, -0.5764800915198548,
      -0.15992691826604832;
  amin << -4259497.406301138, -0.15992691826604832, -0.15992691826604832, -0.5764800915198548, -0.5764800915198548,
      -0.15992691826604832;
  in.min_velocity = vmin;
  in.min_acceleration = amin;
  detail::LineProblem<6> lp;
  EXPECT_FALSE(detail::make_line<6>(in, lp));  // axis 1's displacement is 2.6e-3 off the velocity's direction
  {
    // The per-axis test still takes a line whose displacement carries the rounding
    // of the other axes' positions through d.u (fuzz_sync af7b493e: a displacement
    // of 3.7e-9 from p = 1e-15, off by 2.5e-17, when the other axes start near 1 to
    // 3 and the direction comes from the target acceleration).
    Input<4> line;
    line.current_position << 1.0000000000000001e-15, 1.0000000000000011, 2.0000000000000009, 3.0000000000000009;
    line.target_position << -3.7292915374501325e-09, 0.99999999627070857, 1.9999999962867432, 2.9999999962707085;
    line.target_acceleration << 261266.29936867105, 261266.29936867105, 260142.93273136995, 261266.29936867105;
    line.max_velocity.setConstant(260386.53820869041);
    line.max_acceleration = line.target_acceleration;
    line.max_jerk = line.target_acceleration;
    detail::LineProblem<4> l4;
    EXPECT_TRUE(detail::make_line<4>(line, l4));
  }
  expect_time_synchronised_on_targets(in, 1, 6);  // (axes 1-5 within |p| <= 1: tolerance kPosition)
}

// Fuzzing (fuzz_sync crash-3bdd5a5b…, crash-7f63c25e…): the per-axis off-line test
// weighted every axis's positions by 1 in the rounding that reaches axis i through
// d.u (u_i P): an axis at p = 1e12 with u_0 = -1.8e-10 let axis 1 (u_1 = 2.5e-6)
// take its displacement of 2.5e-7, all of it off the velocity's direction, as
// rounding within 5e-6, and the line ended it at 3.2e-14; in the second input an
// axis at 4e8 with u = 1 let a share of 4.9e-7 be off by 3.4e-8 (bound 1e-6). The
// share is u_i (e.u), |e.u| <= eps sum_j (|p0_j| + |pf_j|) |u_j|: 1e-15 and 4e-10.
TEST(SynchronizerTest, ALineWeighsEachAxisPositionsByItsShareOfTheDirection) {
  Input<6> a;
  a.synchronization = Synchronization::Phase;
  a.current_position << 1000000000000, 0, 0, 0, 0, 0;
  a.current_velocity << -0.00011347546231212483, 1.5847818253070347, 630957.34448019334, 142.21361511653348, 0,
      142.21361511653348;
  a.current_acceleration.setZero();
  a.target_position << 1000000000000, 2.511886431509577e-07, -1.0000000000000001e-15, -1.0000000000000001e-15, 0,
      -1.0000000000000001e-15;
  a.target_velocity.setZero();
  a.target_acceleration.setZero();
  a.max_velocity << 0.00011347546231212483, 1.5847818253070347, 630957.34448019334, 142.21361511653348,
      142.21361511653348, 142.21361511653348;
  a.max_acceleration << 0.0015679446922632003, 251.18864315095772, 634871.14366671455, 9.070065788561708,
      142.21361511653348, 142.21361511653348;
  a.max_jerk << 0.0015684956895008458, 0.0011135061166113794, 7423149980.1779432, 0.71598176364120514,
      7423.1499801779282, 7423.1499801779282;
  Vector<6> amin6;
  amin6 << -0.0015679446922632003, -3.7311877646360188, -634871.14366671455, -9.070065788561708, -142.21361511653348,
      -142.21361511653348;
  a.min_acceleration = amin6;
  Input<3> b;
  b.synchronization = Synchronization::Phase;
  b.current_position << 409038988.60933101, 1.0000000000000001e-15, 1000000000000;
  b.current_velocity << 138312296.56945446, 68.437497025908712, 6.7603957096555547;
  b.current_acceleration.setZero();
  b.target_position << 409038988.67776853, 6.8437498025908712e-08, 1000000000000;
  b.target_velocity.setZero();
  b.target_acceleration.setZero();
  b.max_velocity << 258086154.04180768, 68.437497025908712, 94.60656263768459;
  b.max_acceleration << 258086154.04180768, 127313.73449612981, 68.437497025908712;
  b.max_jerk << 3981071.705534969, 4.0462216369114072, 2799.3604566431823;
  Vector<3> vmin3, amin3;
  vmin3 << -747182.02132851409, -68.437497025908712, -94.60656263768459;
  amin3 << -68437497.025908709, -127313.73449612981, -68.437497025908684;
  b.min_velocity = vmin3;
  b.min_acceleration = amin3;
  detail::LineProblem<6> la;
  detail::LineProblem<3> lb;
  EXPECT_FALSE(detail::make_line<6>(a, la));
  EXPECT_FALSE(detail::make_line<3>(b, lb));
  expect_time_synchronised_on_targets(a, 1, 2);  // (axis 1 within |p| <= 1: tolerance kPosition)
  expect_time_synchronised_on_targets(b, 1, 2);
}

// Fuzzing (fuzz_sync crash-6a91ad29…, beyond the supported range): v_max = 5e11 makes
// the solver's excess over the velocity limits 0.25, and v_min = -8.8e-7 lies within
// it. Four axes go 5 units back: the closed-form rest-to-rest optimum that keeps
// v_min takes 5.66e6 s, the general search of a duration set 614 s within the excess.
// calculate() took the first and refused to stretch three resting axes beyond 1e6 s
// (ErrorNoCommonDuration) where the sets share 614 s. The limit is not resolved by
// the tolerances: ErrorOutOfRange, naming it.
TEST(SynchronizerTest, AVelocityLimitWithinTheLimitToleranceOfZeroIsOutOfRange) {
  Input<7> in;
  in.synchronization = Synchronization::Time;
  in.minimum_duration = 15.126946744769567;
  in.current_position << 0, 1, 2, 3, 4, 5, 6;
  in.current_velocity.setZero();
  in.current_acceleration.setZero();
  in.target_position << -5.0023001938906226, -4.0023001938906226, -3.0023001938906226, -1.9930930604791959, 4, 5, 6;
  in.target_velocity.setZero();
  in.target_acceleration.setZero();
  in.max_velocity << 500230019389.06232, 500230019389.06232, 500230019389.06232, 499309306047.91962,
      1.7662770399664427e-06, 1.7662770399664427e-06, 1.7662770399664427e-06;
  in.max_acceleration << 5.0023001938906235e-05, 5.0023001938906235e-05, 5.0023001938906235e-05,
      4.9930930604791962e-05, 0.00011347546231212483, 0.00011347546231212483, 0.00011347546231212483;
  in.max_jerk << 5.6763832712577012e-05, 5.6763832712577012e-05, 5.6763832712577012e-05, 5.6659354340533905e-05,
      0.00011347546231212483, 0.00011347546231212483, 0.00011347546231212483;
  Vector<7> vmin, amin;
  vmin << -8.8354479794886925e-07, -8.8354479794886925e-07, -8.8354479794886925e-07, -8.8191856311401813e-07,
      -1000000000000, -1000000000000, -1000000000000;
  amin << -5.6763832712577012e-05, -5.6763832712577012e-05, -5.6763832712577012e-05, -5.6659354340533905e-05,
      -0.0001, -0.0001, -0.0001;
  in.min_velocity = vmin;
  in.min_acceleration = amin;
  Trajectory<7> t;
  Validation details;
  EXPECT_EQ(calculate(in, t, &details), Result::ErrorOutOfRange);
  EXPECT_EQ(details.code, Result::ErrorOutOfRange);
  EXPECT_EQ(details.field, Field::MinVelocity);
  EXPECT_EQ(details.axis, 0);
  EXPECT_EQ(details.value, vmin[0]);
}

}  // namespace
// An input from rows of (p0, v0, a0, pf, vf, af, v_max, v_min, a_max, a_min, j_max),
// as the fuzz harnesses print them.
template <int N>
Input<N> input_from_rows(const double (&r)[N][11]) {
  Input<N> in;
  Vector<N> vmin, amin;
  for (int i = 0; i < N; ++i) {
    in.current_position[i] = r[i][0];
    in.current_velocity[i] = r[i][1];
    in.current_acceleration[i] = r[i][2];
    in.target_position[i] = r[i][3];
    in.target_velocity[i] = r[i][4];
    in.target_acceleration[i] = r[i][5];
    in.max_velocity[i] = r[i][6];
    vmin[i] = r[i][7];
    in.max_acceleration[i] = r[i][8];
    amin[i] = r[i][9];
    in.max_jerk[i] = r[i][10];
  }
  in.min_velocity = vmin;
  in.min_acceleration = amin;
  return in;
}

// A phase-synchronised answer lasting T whose every axis the reference checker
// accepts (its start as u_i times the line's, as fuzz_sync checks it).
template <int N>
void expect_phase_line_lasting(const Input<N>& in, double T) {
  Trajectory<N> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_EQ(t.synchronization(), Synchronization::Phase);
  EXPECT_NEAR(t.duration(), T, 1e-9 * (1 + T));
  detail::LineProblem<N> lp;
  ASSERT_TRUE(detail::make_line<N>(in, lp));
  for (int i = 0; i < N; ++i) {
    const AxisProblem ap = detail::axis_problem(in, i);
    testing::CheckOptions opt{16, true, true};
    opt.end_position_scale = std::fabs(ap.target.position - ap.current.position);
    opt.start_velocity_shift = lp.u[i] * lp.line.current.velocity - ap.current.velocity;
    opt.start_acceleration_shift = lp.u[i] * lp.line.current.acceleration - ap.current.acceleration;
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), ap, opt)) << "axis " << i;
    EXPECT_NEAR(t.profile(i).duration(), t.duration(), 1e-9 * (1 + T)) << "axis " << i;
  }
}

TEST(SynchronizerTest, APhaseLineStepsPastTheEdgeOfItsBlockedIntervalWhereStep2RefusesIt) {
  // fuzz_sync 8e7a8d69 and e3e02f40 (inside the supported range): the line's set
  // blocks (0.99126, 3999.0138390542634) s and (1.4e-8, 17.778509202040155) s, and
  // the minimum duration lies inside; step 2 refuses the blocked interval's upper
  // edge by rounding and finishes 1e-9 of it later. The time synchronisation steps
  // past such an edge; the phase path answered ErrorNoSolution.
  {
    const double r[3][11] = {
      {0, 0.99999999999999933, -1.0000000000000001e-15, 0.99101090025666938, 0.99999999999999956, 1.0000000000000001e-15, 0.99999999999999956, -0.99999999999999978, 0.001, -0.001, 0.3925926533410195},
      {1, 0, -0, 1, 0, 0, 0.99999999999999956, -0.99999999999999978, 0.001, -0.001, 0.3925926533410195},
      {2, 0, -0, 2, 0, 0, 0.99999999999999956, -0.99999999999999978, 0.001, -0.001, 0.3925926533410195}};
    Input<3> in = input_from_rows(r);
    in.synchronization = Synchronization::Phase;
    in.minimum_duration = 146.11872781107471;
    expect_phase_line_lasting(in, 3999.0138390542634);
  }
  {
    const double r[3][11] = {
      {0.21220721751735705, 0, 0, 0.21220721751735705, -0, 0, 1643.184291506273, -1643.184291506273, 295520.9235202882, -317.65872199586579, 317.65872199586579},
      {1.212207217517357, -1.6431842915062732e-06, -1021.7356032962671, 1.212207217517357, 1.3642420526593924e-12, -1021.7356038071341, 1643.184291506273, -1643.184291506273, 317.65872199586579, -295520.9235202882, 317.65872199586579},
      {2.2122072175173573, 0, 0, 2.2122072175173573, -0, 0, 1643.184291506273, -1643.184291506273, 295520.9235202882, -317.65872199586579, 317.65872199586579}};
    Input<3> in = input_from_rows(r);
    in.synchronization = Synchronization::Phase;
    in.minimum_duration = 1.0944997993195433;
    expect_phase_line_lasting(in, 17.778509202040155);
  }
}

// A valid line lasting the minimum duration, or ErrorOutOfRange on target_position
// naming `axis`: never ErrorNoSolution.
template <int N>
void expect_line_finished_or_out_of_range(const Input<N>& in, int axis) {
  Trajectory<N> t;
  Validation v;
  const Result res = calculate(in, t, &v);
  ASSERT_TRUE(res == Result::Finished || res == Result::ErrorOutOfRange) << to_string(res);
  if (res == Result::ErrorOutOfRange) {
    EXPECT_EQ(v.field, Field::TargetPosition);
    EXPECT_EQ(v.axis, axis);
  } else if (t.synchronization() == Synchronization::Phase) {
    expect_phase_line_lasting(in, in.minimum_duration);
  } else {
    // No straight line lasting that long: time synchronisation, every axis valid.
    EXPECT_EQ(t.synchronization(), Synchronization::Time);
    EXPECT_GE(t.duration(), in.minimum_duration);
    for (int i = 0; i < N; ++i) {
      EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), detail::axis_problem(in, i))) << "axis " << i;
    }
  }
}

TEST(SynchronizerTest, ALineBeyondTheRangeThatStep2CannotStretchIsTimeOrOutOfRangeNotNoSolution) {
  // fuzz_sync 13fafc8a and e0521a32: every axis inside the supported range, the
  // line's own problem beyond it (its coordinate is the arc length: the start covers
  // 11646 before it can turn, 16740 in e0521a32). Stretched to 7496 s (9769 s), its
  // slow cruise carries the rounding of a velocity change of 4.3e4 (9.4e4) for the
  // whole cruise and ends 7.5e-8 (1.6e-7) off on its stored states, beyond the
  // range's contract (1.1e-8), so step 2 refuses it with ErrorOutOfRange; calculate()
  // answered ErrorNoSolution. A valid straight line, time synchronisation instead
  // (valid), or ErrorOutOfRange naming an axis.
  {
    const double r[7][11] = {
      {0, -0, -0, 0, 0, 0, 521971.82204356423, -521971.82204356423, 521971.82204356423, -1.3498376236816547, 521971.82204356423},
      {1, 11982.17064163967, 0.37626243007896987, 1, -0, -0, 145497.78636276745, -145497.78636276745, 0.37626243007896987, -145497.78636276745, 145497.78636276745},
      {2, 19059.015054307634, 0.59848849876370447, 2, -0, -0, 231430.8970880213, -231430.8970880213, 0.59848849876370447, -231430.8970880213, 231430.8970880213},
      {3, 19059.015054307634, 0.59848849876370447, 3, -0, -0, 231430.8970880213, -231430.8970880213, 0.59848849876370447, -231430.8970880213, 231430.8970880213},
      {4, 19059.015054307634, 0.59848849876370447, 4, -0, -0, 231430.8970880213, -231430.8970880213, 0.59848849876370447, -231430.8970880213, 231430.8970880213},
      {5, 19059.015054307634, 0.59848849876370447, 5, -0, -0, 231430.8970880213, -231430.8970880213, 0.59848849876370447, -231430.8970880213, 231430.8970880213},
      {6, 15850.307088788202, 0.49772910444123497, 6, -0, -0, 192468.01464957107, -192468.01464957107, 0.49772910444123497, -192468.01464957107, 192468.01464957107}};
    Input<7> in = input_from_rows(r);
    in.synchronization = Synchronization::Phase;
    in.minimum_duration = 7496.4705882352937;
    expect_line_finished_or_out_of_range(in, 2);  // the largest share of the line (axes 2 to 5 alike: the first)
  }
  {
    const double r[5][11] = {
      {0, 42715.481715856346, -4.5288613088760445e-16, 4.5288613088760445e-16, 31995.059261876828, 72430.952277855322, 59848.614491996515, -59848.614491996515, 329819.51483666262, -329819.51483666262, 1206218.0155665763},
      {1, 46776.514439984407, -4.9594277742322305e-16, 1.0000000000000004, 35036.883384035005, 79317.084790577035, 65538.522979099027, -65538.522979099027, 361176.01109994901, -361176.01109994901, 1320895.1920112544},
      {2, -54450.75121317061, 5.7730801691280879e-16, 1.9999999999999993, -40785.095753055793, -92329.98445035718, 76290.887688782983, -76290.887688782983, 420431.17919359077, -420431.17919359077, 1537603.5675158787},
      {3, -12572.475313559451, 1.3329826731941636e-16, 3, -9417.1264508178738, -21318.648950478833, 17615.281345921208, -17615.281345921208, 97075.990756644693, -97075.990756644693, 355026.92734124127},
      {4, 41956.511029593246, -4.4483922883356037e-16, 4.0000000000000009, 31426.569545512444, 71143.995714361678, 58785.221497507016, -58785.221497507016, 323959.26619932556, -323959.26619932556, 1184785.8771876325}};
    Input<5> in = input_from_rows(r);
    in.synchronization = Synchronization::Phase;
    in.minimum_duration = 9769.4117647058829;
    expect_line_finished_or_out_of_range(in, 2);  // |u_2| the largest: the axis moving at -5.4e4
  }
}

// Fuzzing (fuzz_sync crash-d9e3f145…, crash-b0b3de0e…): an axis far from zero lent
// the rounding of its positions, 1e-12 of them through W, to an axis at 0 whose
// share of the direction (which came from the velocities) is small but not tiny:
// all of the big axis's displacement counted as rounding, and the line ended the
// small axis at u_i (d.u) from its start, 3.0e-5 and 4.2e-8 from targets within
// 1e-8. An off-line part beyond half an axis's own end tolerance is not a line.
TEST(SynchronizerTest, ALineIsNotTakenWhereItsOffLinePartExceedsHalfAnAxissEndTolerance) {
  Input<2> a;
  a.synchronization = Synchronization::Phase;
  a.current_position << 0, -12197603440.923481;
  a.current_velocity << 0.03486315399914771, 1;
  a.current_acceleration.setZero();
  a.target_position << -1.0000000000000001e-15, -12197603440.922609;
  a.target_velocity.setZero();
  a.target_acceleration.setZero();
  a.max_velocity << 0.03486315399914771, 1;
  a.max_acceleration << 0.0032909904297683235, 1;
  a.max_jerk << 0.001, 1;
  Input<7> b;
  b.synchronization = Synchronization::Phase;
  b.duration_discretization = DurationDiscretization::Discrete;
  b.control_period = 0.0001;
  b.minimum_duration = 783.64189662175193;
  b.current_position << 10000000, 0, 0, 1.0000000000000001e-15, 10000, 0, 0;
  b.current_velocity << 75152.624542284102, 0, 0, 0, -101.65687434136247, 0, -716.10755548943916;
  b.current_acceleration.setZero();
  b.target_position << 9999999.9999956135, 0, 0, 9.9999999999999929e-16, 10000, 1.9762625833649862e-323,
      -1.0000000000000001e-15;
  b.target_velocity.setZero();
  b.target_acceleration.setZero();
  b.max_velocity << 75152.624542284117, 0.1, 0.1, 2.0908970345692728, 101.84024427841676, 0.1, 716.10755548943928;
  b.max_acceleration << 2756.0292204192788, 0.1, 0.1, 124.32985229842946, 10.556729942333291, 0.001,
      239.62804889060536;
  b.max_jerk << 87757090380.968201, 14883.904296623909, 1.4075214564970133, 64067.484799043879, 231.58257699885104,
      0.1, 15848.931924611108;
  Vector<7> amin;
  amin << -1000000000, -0.0010495706390791196, -0.1, -251.18864315095772, -10.556729942333291, -0.001,
      -239.62804889060536;
  b.min_acceleration = amin;
  detail::LineProblem<2> la;
  detail::LineProblem<7> lb;
  EXPECT_FALSE(detail::make_line<2>(a, la));
  EXPECT_FALSE(detail::make_line<7>(b, lb));
  expect_time_synchronised_on_targets(a, 0, 2);
  expect_time_synchronised_on_targets(b, 0, 7);
}

// Fuzzing (fuzz_sync crash-94f51ba9…; 1fc5243f, 4109aa58, 53303d3c, 589dc604 alike):
// beyond the supported range (T* = 6.1e5 s on a 1-us grid) step 2's velocity pulse
// lasted T - 1.1e-7 s, within its own 1e-9 band but 0.11 periods off the grid, and
// calculate() answered Finished off the grid. A discrete answer is on the grid or
// ErrorOutOfRange.
TEST(SynchronizerTest, ADiscreteAnswerIsOnTheGridOrOutOfRange) {
  Input<3> in;
  in.synchronization = Synchronization::Time;
  in.control_interface = ControlInterface::Velocity;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 1e-6;
  in.current_position << -0.99902342259861143, 0.00097657740138856752, 1.0009765774013886;
  in.current_velocity << 220130.91797804445, 219960.35146420696, 242912.67147842521;
  in.current_acceleration << 291057.79702796612, 290832.27344309096, 321179.90366868954;
  in.target_position = in.current_position;
  in.target_velocity << -145528.89851398306, -145416.13672154548, -160589.95183434477;
  in.target_acceleration = in.current_acceleration;
  in.max_velocity = in.current_acceleration;
  in.max_acceleration = in.current_acceleration;
  in.max_jerk = in.current_acceleration;
  in.min_velocity = Vector<3>(-in.current_acceleration);
  Vector<3> amin;
  amin << -1.0685052845120337, -1.0676773625505476, -1.1790868612809786;
  in.min_acceleration = amin;
  Trajectory<3> t;
  Validation v;
  const Result r = calculate(in, t, &v);
  ASSERT_TRUE(r == Result::Finished || r == Result::ErrorOutOfRange) << to_string(r);
  if (r == Result::ErrorOutOfRange) {
    EXPECT_EQ(v.field, Field::Duration);
    return;
  }
  for (int i = 0; i < 3; ++i) {
    const double periods = t.profile(i).duration() / in.control_period;
    EXPECT_NEAR(periods, std::round(periods), 1e-3) << "axis " << i;
  }
}

// Fuzzing (fuzz_sync crash-ca3408a1…, d75d0773… with norm limits, 1bdb213d): 7 resting axes
// whose longest optimum lies one ulp past 100002 s, 1.5e-8 periods of 1 ms. The
// grid rounded T / dt with 1e-9 periods and took 100002.001 s, while every axis
// accepts 100002 s (that optimum within lasting_band, 1e-7 periods, of it).
TEST(SynchronizerTest, AnOptimumAnUlpPastAMultipleTakesThatMultiple) {
  const double r[7][11] = {
      {0, 0, 0, 1687.2715011398341, 0, 0, 0.016872715011398341, -0.016872715011398341, 0.016872715011398341,
       -0.016872715011398341, 0.016872715011398341},
      {1, 0, 0, 1688.2715011398341, 0, 0, 0.016872715011398341, -0.016872715011398341, 0.016872715011398341,
       -0.016872715011398341, 0.016872715011398341},
      {2, 0, 0, 2, 0, 0, 0.1, -0.1, 0.1, -0.1, 0.1},
      {3, 0, 0, 1661.9507770801131, 0, 0, 0.016589507770801131, -0.016589507770801131, 0.016589507770801131,
       -0.016589507770801131, 0.016589507770801131},
      {4, 0, 0, 5843.6045705505685, 0, 0, 0.058396045705505689, -0.058396045705505689, 0.058396045705505689,
       -0.058396045705505689, 0.058396045705505689},
      {5, 0, 0, 5, 0, 0, 0.1, -0.1, 0.1, -0.1, 0.1},
      {6, 0, 0, 7585.7843334565177, 0, 0, 0.075797843334565185, -0.075797843334565185, 0.075797843334565185,
       -0.075797843334565185, 0.075797843334565185}};
  Input<7> in = input_from_rows(r);
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.001;
  Trajectory<7> t;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_GT(t.independent_min_durations()[3], 100002.0);  // the ulp past the multiple
  EXPECT_NEAR(t.duration(), 100002.0, 1e-7);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(t.profile(i).duration(), 100002.0, 1e-7) << "axis " << i;
  // (fuzz_sync 1bdb213d) With a period of 1 us, 1e-7 periods is 1e-13 s, below the
  // ulp of 1.5e-11 s: the band's floor of 2 eps T keeps the optimum for 100002 s.
  in.control_period = 1e-6;
  ASSERT_EQ(calculate(in, t), Result::Finished);
  EXPECT_NEAR(t.duration(), 100002.0, 1e-10);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(t.profile(i).duration(), 100002.0, 1e-10) << "axis " << i;
}

// Fuzzing (fuzz_sync crash-c532d160…): a line whose start is its target, moving
// (its set: 0 to 3.5e-13 s, then blocked for good), with a minimum duration of
// 0.078 s on a 1-ms grid. next_feasible() gives inf, whose band is inf too, and
// next_multiple's inf - inf made T = 0: Finished below the minimum duration.
TEST(SynchronizerTest, NoFeasibleDurationLeftIsNotTheMultipleZero) {
  const double r[3][11] = {
      {-6.7212644069646643, 16605.918497264465, -1.2791423781433748, -6.7212644069646892, 16605.918497264465,
       -1.2791423781433748, 551031.55628215685, 0, 551031.55628215685, -551031.55628215685, 551031.55628215685},
      {-5.7212644069646643, 16605.918497264465, -1.2791423781433748, -5.7212644069646892, 16605.918497264465,
       -1.2791423781433748, 551031.55628215685, -551031.55628215685, 955.18386213083454, -955.18386213083454,
       564.25616180340228},
      {-4.7212644069646643, 16605.918497264465, -1.2791423781433748, -4.7212644069646892, 16605.918497264465,
       -1.2791423781433748, 551031.55628215685, 0, 551031.55628215685, -551031.55628215685, 551031.55628215685}};
  Input<3> in = input_from_rows(r);
  in.synchronization = Synchronization::Phase;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.001;
  in.minimum_duration = 0.077785382821766932;
  EXPECT_EQ(detail::next_multiple(std::numeric_limits<double>::infinity(), 0.001),
            std::numeric_limits<double>::infinity());
  Trajectory<3> t;
  const Result res = calculate(in, t);
  if (res == Result::Finished) {
    EXPECT_GE(t.duration(), in.minimum_duration - 1e-10);
  } else {
    EXPECT_EQ(res, Result::ErrorNoCommonDuration);  // forward-only axes 0 and 2
  }
}

// Fuzzing (fuzz_sync crash-6b6def0e…): the direction of a displacement of -663002
// gives the axis at rest u_1 = -2.8e-14, and the norm test took the target
// velocity of 4.4e8 as parallel (its off-line part 1.2e-5 within 1e-12 of the
// norm): the line ended axis 1 at -1.2e-5 against a velocity tolerance of 1e-8.
TEST(SynchronizerTest, ALineIsNotTakenWhereATargetVelocityIsOffItByMoreThanHalfAnAxissTolerance) {
  const double r[2][11] = {
      {1.0000000000000001e-15, -199337316.99349806, -323980.47161238175, -663002.58375263214, 436018038.07961369,
       48080.032955238712, 436019193.92439818, -436019193.92439818, 312653.79636054463, -439958.70727618475,
       999999.99999999988},
      {0.078004330764679233, 0, 0, 0.078004349410788945, 0, 0, 0.43995870727618475, -0.71981572856638387, 1,
       -6.708524237739149, 0.14735607586136346}};
  Input<2> in = input_from_rows(r);
  in.synchronization = Synchronization::Phase;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 0.01;
  in.minimum_duration = 889.24126506303674;
  detail::LineProblem<2> lp;
  EXPECT_FALSE(detail::make_line<2>(in, lp));
  Trajectory<2> t;
  const Result res = calculate(in, t);
  ASSERT_TRUE(res == Result::Finished || res == Result::ErrorOutOfRange) << to_string(res);
  if (res == Result::Finished) {
    EXPECT_NEAR(t.profile(1).end_state().velocity, 0.0, tolerance::scaled(tolerance::kVelocity, 0.72));
  }
}

// Fuzzing (fuzz_sync crash-96f395c2…, beyond the range): axis 4's set is its
// isolated optimum 72446.384437 s, then blocked to 5e13 s; a step-2 refusal there
// (axes at 1e12) stepped T past it, and calculate() reported ErrorNoCommonDuration
// where the scan of the sets finds 72446 s. After such a refusal beyond the range
// the answer is ErrorOutOfRange.
TEST(SynchronizerTest, NoCommonDurationAfterARefusalBeyondTheRangeIsOutOfRange) {
  const double r[7][11] = {
      {-1000000000000, 8131.1646646880918, -4.9478104375606123e-05, -999999999999.99988, 8131.1646646880918, -4.9478104375606123e-05,
       30491.867492580346, 0, 0.00010602450937629883, -0.00010602450937629883, 0.034145488738336019},
      {-1000000000000, 91.054636635562716, -159.34561411223476, -999990000000, 245.41923491902671, 245.0440956515879,
       341.45488738336019, 0, 341.45488738336019, -341.45488738336019, 341.45488738336019},
      {0, 2.0671897997994484, 2.0641176084237678, 10, 2.0641176084237673, 2.0641176084237678,
       2.8762294543609879, -2.8762294543609874, 2.8762294543609879, -2.8762294543609879, 409.0389886093306},
      {0, 20641.176084237675, 20641.176084237679, 100000, 20641.176084237675, 20641.176084237679,
       28762.294543609878, -28762.294543609874, 28762.294543609878, -29406.051480523995, 4090389.8860933059},
      {0, -296.61847282518409, -0.00046666666666666666, -18864744.493504729, -224.17341044149271, -0.00046666666666666666,
       9.9999999999999995e-07, -305.69101460203552, 0.001, -0.001, 0.0016270981390993536},
      {-1000000000000, 91.054636635562716, -159.34561411223476, -999999999999.99988, 91.054636635562716, -159.34561411223476,
       341.45488738336019, 0, 341.45488738336019, -341.45488738336019, 341.45488738336019},
      {12275.420917374531, 0, 341.45488738336019, 12275.420917374531, 0, 0,
       341.45488738336019, -341.45488738336019, 341.45488738336019, -341.45488738336002, 1.0820348411685234}};
  Input<7> in = input_from_rows(r);
  in.synchronization = Synchronization::TimeIfNecessary;
  Trajectory<7> t;
  Validation v;
  const Result res = calculate(in, t, &v);
  EXPECT_TRUE(res == Result::Finished || res == Result::ErrorOutOfRange) << to_string(res) << " " << describe(v);
}

}  // namespace softmotion

namespace softmotion {
namespace {

// Two collinear axes, u = (0.6, 0.8): the line's velocity limit comes from axis 1
// (0.88 / 0.8 = 1.1), its jerk limit from axis 0 (0.6 / 0.6 = 1). Both axes start
// inside their own admissible sets, at rest at their targets' distances 1.2 and 1.6.
Input<2> mixed_limit_line(double v, double a) {
  Input<2> in;
  in.synchronization = Synchronization::Phase;
  in.current_velocity << 0.6 * v, 0.8 * v;
  in.current_acceleration << 0.6 * a, 0.8 * a;
  in.target_position << 1.2, 1.6;
  in.max_velocity << 10, 0.88;
  in.max_acceleration << 10, 10;
  in.max_jerk << 0.6, 100;
  return in;
}

void expect_time_fallback_within_limits(const Input<2>& in) {
  Trajectory<2> t;
  Validation d;
  ASSERT_EQ(calculate(in, t, &d), Result::Finished) << describe(d);
  EXPECT_EQ(t.synchronization(), Synchronization::Time);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(t.profile(i).brake_phase_count(), 0) << "axis " << i;
    EXPECT_TRUE(testing::ProfileIsValid(t.profile(i), detail::axis_problem(in, i))) << "axis " << i;
  }
}

TEST(SynchronizerTest, PhaseNeverTakesAnAxisPastItsLimitsAndFallsBackToTime) {
  // Line start (v, a) = (1, 1): v + a²/(2j) = 1.5 above the line's 1.1, so the line
  // would brake through axis 1's velocity limit (0.8 × 1.5 = 1.2 > 0.88), though each
  // axis alone starts where it can stay within its own limits.
  const Input<2> in = mixed_limit_line(1.0, 1.0);
  detail::LineProblem<2> lp;
  ASSERT_TRUE(detail::make_line<2>(in, lp));
  Profile line;
  ASSERT_EQ(solve_min_time(lp.line, line), Result::Finished);
  ASSERT_GT(line.brake_phase_count(), 0);  // the straight line would brake
  expect_time_fallback_within_limits(in);
}

TEST(SynchronizerTest, PhaseFallsBackToTimeWhereNoStraightLineReachesTheTarget) {
  // From rest to (v, a) = (0.9, -0.9) along the line: the velocity just before would
  // be 0.9 + 0.81/2 = 1.305 above the line's limit 1.1, so no straight line arrives
  // there; each axis alone does (axis 0: 0.54 + 0.2916/1.2 < 10; axis 1: 0.72 +
  // 0.5184/200 < 0.88). Time synchronisation answers, reported.
  Input<2> in = mixed_limit_line(0.0, 0.0);
  in.target_velocity << 0.6 * 0.9, 0.8 * 0.9;
  in.target_acceleration << 0.6 * -0.9, 0.8 * -0.9;
  detail::LineProblem<2> lp;
  ASSERT_TRUE(detail::make_line<2>(in, lp));
  Profile line;
  EXPECT_EQ(solve_min_time(lp.line, line), Result::ErrorTargetUnreachable);
  expect_time_fallback_within_limits(in);
}

}  // namespace
}  // namespace softmotion
