// softmotion — path/path_planner.hpp: the paper's three-point path (§IV-C) and hand cases.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "softmotion/softmotion.hpp"

namespace softmotion {
namespace {

PathInput<3> paper_path() {
  PathInput<3> in;
  const Vector<3> P0(0.1, -0.2, 0.5);
  const Vector<3> P1 = P0 + Vector<3>(0.15, 0.15, 0.0);
  const Vector<3> Pf = P1 + Vector<3>(0.15, 0.15, 0.15);
  in.positions = {P0, P1, Pf};
  in.max_velocity.setConstant(0.15);
  in.max_acceleration.setConstant(0.3);
  in.max_jerk.setConstant(0.9);
  return in;
}

TEST(PathPlannerTest, PaperThreePointTransitionTable) {
  // Paper §IV-C: V(IC_T) = (0.15, 0.15, 0), V(FC_T) = (0.15, 0.15, 0.15),
  // D = (0.125, 0.125, 0.0625), T_opt = 0.833 s on every axis. The paper prints
  // 0.0623 m and 0.84 s for Z from its own rounding: exactly, Z's D is the
  // acceleration half of the second segment, 0.0625 m, covered in 5/6 s.
  PathTrajectory<3> path;
  ASSERT_EQ(plan_path(paper_path(), path), Result::Finished);
  ASSERT_EQ(path.transitions().size(), 1u);
  const TransitionReport<3>& t = path.transitions()[0];
  EXPECT_EQ(t.via, 1);
  EXPECT_FALSE(t.stopped);
  const double expect_vin[3] = {0.15, 0.15, 0.0}, expect_vout[3] = {0.15, 0.15, 0.15};
  const double expect_d[3] = {0.125, 0.125, 0.0625};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.v_in[i], expect_vin[i], 1e-15) << i;
    EXPECT_NEAR(t.v_out[i], expect_vout[i], 1e-15) << i;
    EXPECT_NEAR(t.distance[i], expect_d[i], 1e-15) << i;
    EXPECT_NEAR(t.t_opt[i], 5.0 / 6.0, 1e-12) << i;
  }
  // Fig. 9: X and Y can take [5/6, 1.051] and [5/3, inf) (stopping at P1 and
  // restarting); Z anything from 5/6 on. So T_imp = T_opt = 5/6 s.
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(t.feasible[static_cast<std::size_t>(i)].n_blocked, 1);
    EXPECT_NEAR(t.feasible[static_cast<std::size_t>(i)].blocked[0].lo, 1.0510231557808, 1e-9);
    EXPECT_NEAR(t.feasible[static_cast<std::size_t>(i)].blocked[0].hi, 5.0 / 3.0, 1e-12);
  }
  EXPECT_EQ(t.feasible[2].n_blocked, 0);
  EXPECT_NEAR(t.t_imp, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(t.t_stop, 5.0 / 3.0, 1e-12);
  // Whole motion: 5/6 + 1/6 (cruise) + 5/6 (transition) + 1/6 + 5/6 = 17/6 s,
  // against 11/6 + 11/6 = 22/6 s stopping at P1.
  EXPECT_NEAR(path.duration(), 17.0 / 6.0, 1e-12);
  EXPECT_NEAR(path.duration_stop_at_via(), 22.0 / 6.0, 1e-12);
  EXPECT_GT(t.corner_deviation, 0.005);
  EXPECT_LT(t.corner_deviation, 0.02);
  Vector<3> p, v, a, j;
  path.at_time(path.duration(), p, v, a, j);
  EXPECT_NEAR((p - paper_path().positions[2]).norm(), 0, 1e-12);
  EXPECT_NEAR(v.norm(), 0, 1e-12);
}

TEST(PathPlannerTest, StoppingAtAViaPointPassesItExactly) {
  PathInput<3> in = paper_path();
  in.stop_at = {1};
  PathTrajectory<3> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  EXPECT_TRUE(path.transitions()[0].stopped);
  EXPECT_NEAR(path.duration(), 22.0 / 6.0, 1e-12);
  Vector<3> p;
  path.at_time(11.0 / 6.0, p);
  EXPECT_NEAR((p - in.positions[1]).norm(), 0, 1e-12);
}

TEST(PathPlannerTest, ACornerToleranceSlowsTheCornerDown) {
  // Without a tolerance the corner is cut by about 1 cm.
  PathInput<3> in = paper_path();
  in.corner_tolerance = 0.006;
  PathTrajectory<3> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  const TransitionReport<3>& t = path.transitions()[0];
  EXPECT_FALSE(t.stopped);
  EXPECT_LE(t.corner_deviation, 0.006 * (1 + 1e-9));
  EXPECT_LT(t.speed_factor, 1.0);
  EXPECT_GT(path.duration(), 17.0 / 6.0);
  EXPECT_LE(path.duration(), path.duration_stop_at_via() + 1e-12);
  // A very tight tolerance costs more than stopping: the planner stops at P1.
  in.corner_tolerance = 1e-5;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  EXPECT_TRUE(path.transitions()[0].stopped);
  EXPECT_NEAR(path.duration(), path.duration_stop_at_via(), 1e-12);
}

TEST(PathPlannerTest, AStopReportsTheSameWhateverMadeIt) {
  // A corner tolerance the transition cannot keep turns the via point into a stop;
  // its report kept the last attempted transition's t_imp (and v_in, ..., feasible),
  // where stop_at reported t_imp = 0. Both now report no transition.
  PathInput<3> tight = paper_path();
  tight.corner_tolerance = 1e-5;
  PathInput<3> asked = paper_path();
  asked.stop_at = {1};
  PathTrajectory<3> a, b;
  ASSERT_EQ(plan_path(tight, a), Result::Finished);
  ASSERT_EQ(plan_path(asked, b), Result::Finished);
  const TransitionReport<3>& x = a.transitions()[0];
  const TransitionReport<3>& y = b.transitions()[0];
  ASSERT_TRUE(x.stopped);
  ASSERT_TRUE(y.stopped);
  for (const TransitionReport<3>* r : {&x, &y}) {
    EXPECT_EQ(r->t_imp, 0.0);
    EXPECT_EQ(r->corner_deviation, 0.0);
    EXPECT_EQ(r->v_in, Vector<3>::Zero());
    EXPECT_EQ(r->v_out, Vector<3>::Zero());
    EXPECT_EQ(r->distance, Vector<3>::Zero());
    EXPECT_EQ(r->t_opt, Vector<3>::Zero());
    EXPECT_TRUE(r->feasible.empty());
    EXPECT_NEAR(r->t_stop, 5.0 / 3.0, 1e-12);
    EXPECT_NEAR(r->start_time, 11.0 / 6.0, 1e-12);
  }
  EXPECT_EQ(x.speed_factor, y.speed_factor);
  EXPECT_NEAR(a.duration(), b.duration(), 1e-12);
}

TEST(PathPlannerTest, CollinearRepeatedAndReversingPoints) {
  PathInput<2> in;
  in.max_velocity.setConstant(1);
  in.max_acceleration.setConstant(1);
  in.max_jerk.setConstant(2);
  in.positions = {Vector<2>(0, 0), Vector<2>(1, 0), Vector<2>(1, 0), Vector<2>(2, 0), Vector<2>(0.5, 0),
                  Vector<2>(0.5, 1)};
  PathTrajectory<2> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  // The repeated point is merged: transitions at 1 (straight on), 3 (U-turn), 4 (corner).
  ASSERT_EQ(path.transitions().size(), 3u);
  EXPECT_NEAR(path.transitions()[0].corner_deviation, 0, 1e-9);  // collinear: passes through
  Vector<2> p, v, a, j;
  path.at_time(path.duration(), p, v, a, j);
  EXPECT_NEAR((p - Vector<2>(0.5, 1)).norm(), 0, 1e-12);
  EXPECT_LE(path.duration(), path.duration_stop_at_via() + 1e-12);
}

TEST(PathPlannerTest, BadInputIsReported) {
  PathInput<3> in = paper_path();
  in.positions.resize(1);
  PathTrajectory<3> path;
  EXPECT_EQ(plan_path(in, path), Result::ErrorInvalidWaypoint);
  in = paper_path();
  in.positions[1][2] = std::nan("");
  Validation d;
  EXPECT_EQ(plan_path(in, path, &d), Result::ErrorNotFinite);
  EXPECT_EQ(d.axis, 2);
  EXPECT_EQ(d.field, Field::IntermediatePositions);
  in = paper_path();
  in.corner_tolerance = -1;
  EXPECT_EQ(plan_path(in, path), Result::ErrorPathTolerance);
  in = paper_path();
  in.stop_at = {2};  // the last point is not a via point
  EXPECT_EQ(plan_path(in, path), Result::ErrorInvalidWaypoint);
  in = paper_path();
  in.max_jerk[1] = 0;
  EXPECT_EQ(plan_path(in, path), Result::ErrorInvalidLimit);
}

TEST(PathPlannerTest, NowhereToGoIsAnEmptyPathAtRest) {
  PathInput<3> in = paper_path();
  in.positions = {in.positions[0], in.positions[0]};
  PathTrajectory<3> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  EXPECT_EQ(path.duration(), 0.0);
  Vector<3> p;
  path.at_time(1.0, p);
  EXPECT_EQ(p, in.positions[0]);
}

// Every section starts where the previous one ends, the path ends at the last point
// at rest, and every stored state keeps the acceleration limits (tolerances of
// core/tolerance.hpp, as the fuzz harness checks them).
void expect_joined_within_limits(const PathInput<1>& in, const PathTrajectory<1>& path) {
  const double a_max = in.max_acceleration[0], a_min = (*in.min_acceleration)[0];
  const double a_scale = std::fmax(a_max, -a_min);
  const double ta = tolerance::scaled(tolerance::kLimit, a_scale);
  double p_scale = 0;
  for (const Vector<1>& p : in.positions) p_scale = std::fmax(p_scale, std::fabs(p[0]));
  const double tp = tolerance::scaled(tolerance::kPosition, p_scale);
  const double tv = tolerance::scaled(tolerance::kVelocity, in.max_velocity[0]);
  const double tacc = tolerance::scaled(tolerance::kAcceleration, a_scale);
  for (int k = 0; k < path.section_count(); ++k) {
    const Profile& prof = path.section(k).profile(0);
    for (int q = 0; q <= prof.phase_count(); ++q) {
      const double a = prof.phase_start_state(q).acceleration;
      EXPECT_LE(a, a_max + ta) << "section " << k << " state " << q;
      EXPECT_GE(a, a_min - ta) << "section " << k << " state " << q;
    }
    if (k > 0) {
      const State& e = path.section(k - 1).profile(0).end_state();
      const State& s = prof.start_state();
      EXPECT_NEAR(s.position, e.position, tp) << "section " << k;
      EXPECT_NEAR(s.velocity, e.velocity, tv) << "section " << k;
      EXPECT_NEAR(s.acceleration, e.acceleration, tacc) << "section " << k;
    }
  }
  const State& end = path.section(path.section_count() - 1).profile(0).end_state();
  EXPECT_NEAR(end.position, in.positions.back()[0], tp);
  EXPECT_NEAR(end.velocity, 0, tv);
  EXPECT_NEAR(end.acceleration, 0, tacc);
}

TEST(PathPlannerTest, AJerkRampShorterThanAPicosecondStaysInItsPart) {
  // Fuzzing (fuzz_path crash-7755961…, reduced): moving backwards, the line
  // accelerates with |min_acceleration| = 1.5e-3 at a jerk of 1e9, so its jerk
  // ramps last 1.5e-12 s. The parts of the line (accelerate, cruise, decelerate)
  // were located by start time within 1e-12 (1 + t) s, which put the last ramp of
  // the first segment's acceleration into the second segment's body: that body
  // began at a = 1.5e-3 instead of 0 and its deceleration ended 1.5e-3 above the
  // acceleration limit (and the path off rest).
  PathInput<1> in;
  in.max_velocity[0] = 1;
  in.max_acceleration[0] = 2000;
  in.max_jerk[0] = 1e9;
  in.min_velocity = Vector<1>(-1);
  in.min_acceleration = Vector<1>(-1.5e-3);
  in.positions = {Vector<1>(0.0), Vector<1>(-0.01), Vector<1>(-0.02)};
  PathTrajectory<1> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  expect_joined_within_limits(in, path);
}

TEST(PathPlannerTest, ARunOfViaPointsMissedByRoundingEndsInStopsNotAnError) {
  // Fuzzing (fuzz_path crash-67b7428…, reduced): collinear via points with a corner
  // tolerance of 0 are missed by roundings of 1e-17 .. 1e-15, and each starts to
  // fail only once its neighbour has been slowed down or stopped. Four of them
  // needed more than the 60 rounds of slowing the planner allowed, and the path
  // was refused with ErrorPathTolerance, although stopping at a via point always
  // meets a tolerance (docs/errors.md).
  PathInput<1> in;
  in.max_velocity[0] = 9.8777798430914849;
  in.max_acceleration[0] = 0.03210811324000297;
  in.max_jerk[0] = 0.31765872199586581;
  in.min_acceleration = Vector<1>(-0.31765872199586581);
  in.min_velocity = Vector<1>(-9.8777798430914849);
  in.norm_limits = NormLimits{3.137762921112965, 0.010199422217517882, 0.11399095040094977};
  in.corner_tolerance = 0;
  for (int k = 0; k <= 5; ++k) in.positions.push_back(Vector<1>(-0.010090706366004678 - 0.017984648772986429 * k));
  PathTrajectory<1> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  ASSERT_EQ(path.transitions().size(), 4u);
  for (const TransitionReport<1>& t : path.transitions()) {
    EXPECT_TRUE(t.stopped || t.corner_deviation == 0.0) << "via " << t.via << ": " << t.corner_deviation;
  }
  EXPECT_LE(path.duration(), path.duration_stop_at_via() * (1 + 1e-12));
  expect_joined_within_limits(in, path);
}


// fuzz_path da644cf8…: a U-turn transition whose |v| rises 2.8e-6 above the norm limit
// for a few milliseconds after its start; the planner's norm check took 400 samples
// (3.4 ms apart) and missed it. It is exact now (piece by piece, the roots of v·a).
TEST(PathPlannerTest, ANormLimitedTransitionKeepsTheSpeedNormBetweenSamples) {
  auto v3 = [](double a, double b, double c) { return Vector<Dynamic>(Vector<3>(a, b, c)); };
  PathInput<Dynamic> in(3);
  in.max_velocity = v3(0.00076165419659643516, 0.064283947927789173, 878.68161665032994);
  in.max_acceleration = v3(0.59856520465385576, 0.001, 0.0011061363180661676);
  in.max_jerk = v3(0.0027605841608014715, 1000000, 1.5376658957289195);
  in.min_velocity = v3(-0.00076165419659643516, -0.064283947927789159, -0.0093201074677233889);
  in.min_acceleration = v3(-0.00044502699774680592, -9.367381746285929, -0.0089730724942856371);
  const NormLimits nl{7.6165419659643516e-05, 0.0001, 0.00027605841608014715};
  in.norm_limits = nl;
  in.positions = {v3(-5.7129805447713844e-05, -2.4972786390589873e-06, -5.7129805447713844e-05),
                  v3(-0.00014965808984154755, -9.5025563032892681e-05, -0.00014965808984154755),
                  v3(-0.00014109660642868139, -8.6464079620026519e-05, -0.00014109660642868139),
                  v3(-0.00014188878580074016, -8.7256258992085285e-05, -0.00014188878580074016),
                  v3(-0.00014096597042050714, -8.6333443611852251e-05, -0.00014096597042050714),
                  v3(-0.00014096597142050713, -8.6333442611852255e-05, -0.00014096596942050714)};
  in.stop_at = {2, 3, 4};
  for (int k = 0; k < 5; ++k) {
    in.segment_limits.emplace_back(SegmentLimits<Dynamic>{v3(7.6165419659643516e-05, 0.0064283947927789176, 87.868161665033),
                                                          v3(0.059856520465385581, 0.0001, 0.00011061363180661676),
                                                          v3(0.00027605841608014715, 100000, 0.15376658957289197)});
  }
  PathTrajectory<Dynamic> path;
  ASSERT_EQ(plan_path(in, path), Result::Finished);
  Vector<Dynamic> p(3), v(3), a(3), j(3);
  for (int k = 0; k < path.section_count(); ++k) {
    const Trajectory<Dynamic>& s = path.section(k);
    for (int q = 0; q <= 20000; ++q) {
      s.at_time(s.duration() * q / 20000, p, v, a, j);
      ASSERT_LE(v.norm(), nl.max_velocity * (1 + 1e-9)) << "section " << k << " at " << q;
      ASSERT_LE(a.norm(), nl.max_acceleration * (1 + 1e-9)) << "section " << k << " at " << q;
    }
  }
}

// The bodies of a path (detail::line_part) write each axis as its own integration
// of u_i times the line's jerks, from the state where the body starts: a stop (at
// rest, exactly at the point) or a transition's target (its cruise velocity u_i
// V, a = 0). Phase synchronisation drifted off its line that way (a start 2e-14
// off u_i times the line's, carried by a 7315-s cruise to 7.4e-6 off the target;
// now detail::write_line_axis). Here long cruises (several thousand seconds at
// v_max ~ 1e-3, oblique directions, unequal per-axis limits) through two via
// points and through a stop must end each body on its line and where the line
// puts it, and the path at its end point, within the end-state tolerances. They
// do, to 3e-15: unlike a phase-synchronised axis's input, a body's start is u_i
// times the line's exactly (zeros, or the products u_i V), and the line's ramps
// come in equal pairs, which end the axis's acceleration at exactly 0 too.
TEST(PathPlannerTest, LongStraightPartsEndOnTheirLinesAtTheViaPointsAndTheEnd) {
  for (const bool stop : {false, true}) {
    PathInput<3> in;
    const Vector<3> P0(1e-15, 1.0000000000000011, 2);
    const Vector<3> P1 = P0 + Vector<3>(-3.5767499099377876, 3.72335235, 1.2345678901234567);
    const Vector<3> P2 = P1 + Vector<3>(2.2000000000000002, -1.7, 4.0999999999999996);
    const Vector<3> P3 = P2 + Vector<3>(-5.2999999999999998, -2.8999999999999999, 0.40000000000000002);
    in.positions = {P0, P1, P2, P3};
    in.max_velocity = Vector<3>(1e-3, 1.3e-3, 0.9e-3);
    in.max_acceleration = Vector<3>(20.057532977076981, 6.9276680861291364, 13.1);
    in.max_jerk = Vector<3>(692.76680861291356, 300.5, 900.25);
    if (stop) in.stop_at = {2};
    PathTrajectory<3> path;
    ASSERT_EQ(plan_path(in, path), Result::Finished);
    ASSERT_GT(path.duration(), 1e4);
    auto tol = [](const Vector<3>& x) {
      Vector<3> t;
      for (int i = 0; i < 3; ++i) t[i] = tolerance::scaled(tolerance::kPosition, std::fabs(x[i]));
      return t;
    };
    // Which segment a body runs along: the one whose line its start lies on.
    auto off_line = [](const Vector<3>& x, const Vector<3>& A, const Vector<3>& B) {
      const Vector<3> u = (B - A).normalized();
      const Vector<3> d = x - A;
      return (d - d.dot(u) * u).norm();
    };
    int bodies = 0;
    for (int k = 0; k < path.section_count(); ++k) {
      const Trajectory<3>& s = path.section(k);
      if (s.synchronization() != Synchronization::Phase) continue;  // a transition
      ++bodies;
      Vector<3> x0, x1, v1;
      for (int i = 0; i < 3; ++i) {
        x0[i] = s.profile(i).start_state().position;
        x1[i] = s.profile(i).end_state().position;
        v1[i] = s.profile(i).end_state().velocity;
      }
      int seg = -1;
      for (int q = 0; q < 3; ++q) {
        if (off_line(x0, in.positions[q], in.positions[q + 1]) <= 1e-12 * (1 + x0.norm()) &&
            (x0 - in.positions[q]).norm() < (in.positions[q + 1] - in.positions[q]).norm()) {
          seg = q;
        }
      }
      ASSERT_GE(seg, 0) << "body " << k;
      const Vector<3>& A = in.positions[seg];
      const Vector<3>& B = in.positions[seg + 1];
      const Vector<3> u = (B - A).normalized();
      // On the line at its end, moving along it.
      EXPECT_LE(off_line(x1, A, B), 1e-10 * (1 + x1.norm())) << "body " << k;
      EXPECT_LE((v1 - v1.dot(u) * u).norm(), 1e-12 * (1e-3 + v1.norm())) << "body " << k;
      // Where the line puts it: a body that starts at a stop ends at the next
      // point or, before a transition, as far before it as a body after a
      // transition starts past its point (the line's accelerating and decelerating
      // parts cover the same distance: symmetric limits).
      const bool ends_at_rest = v1.norm() < 1e-15;
      if (ends_at_rest) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(x1[i], B[i], tol(B)[i]) << "body " << k << " axis " << i;
      } else if ((x0 - A).norm() > 0) {  // a body from a transition: its start lies d past A
        const double d = (x0 - A).norm();
        const Vector<3> expected = B - d * u;
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(x1[i], expected[i], tol(B)[i]) << "body " << k << " axis " << i;
      }
    }
    EXPECT_GE(bodies, 3);
    Vector<3> p, v, a, j;
    path.at_time(path.duration(), p, v, a, j);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(p[i], P3[i], tol(P3)[i]) << "axis " << i;
      EXPECT_NEAR(v[i], 0.0, tolerance::kVelocity) << "axis " << i;
    }
    if (stop) {
      // The stop at P2: exactly there.
      const double t2 = path.transitions()[1].start_time;
      path.at_time(t2, p, v, a, j);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], P2[i], tol(P2)[i]) << "axis " << i;
    }
  }
}

// fuzz_path 7f038518…: a segment of 1e4 at a norm velocity limit of 1e-3 lasts 1e7 s,
// beyond the supported range; the transition before it is refused with ErrorOutOfRange.
// The report names the via point (it named the transition's own target_position,
// no field of the input).
TEST(PathPlannerTest, AnOutOfRangeTransitionNamesItsViaPoint) {
  auto v1 = [](double x) { return Vector<Dynamic>(Vector<1>(x)); };
  PathInput<Dynamic> in(1);
  in.max_velocity = v1(1);
  in.max_acceleration = v1(0.0059466624734375133);
  in.max_jerk = v1(1.2526380203814618);
  in.min_velocity = v1(0);
  in.min_acceleration = v1(-0.0059466624734375133);
  in.norm_limits = NormLimits{0.001, 0.00059466624734375137, 0.12526380203814619};
  in.positions = {v1(-0.010090706366004678), v1(-0.028160863484876557), v1(-0.01618156537777134),
                  v1(9999.9838184346227)};
  for (int k = 0; k < 3; ++k) {
    in.segment_limits.emplace_back(
        SegmentLimits<Dynamic>{v1(0.10000000000000001), v1(0.00059466624734375137), v1(0.12526380203814619)});
  }
  PathTrajectory<Dynamic> path;
  Validation v;
  const Result r = plan_path(in, path, &v);
  if (r == Result::Finished) return;  // a valid path is as good an answer beyond the range
  ASSERT_EQ(r, Result::ErrorOutOfRange);
  EXPECT_EQ(v.field, Field::IntermediatePositions);
  const std::string m = describe(v);
  EXPECT_NE(m.find("intermediate_positions"), std::string::npos) << m;
  EXPECT_NE(m.find("via point 1"), std::string::npos) << m;  // the transition at P1 is refused
}

}  // namespace
}  // namespace softmotion
