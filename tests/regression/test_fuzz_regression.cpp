// softmotion — regression cases found by the fuzzers (tests/fuzz, docs/reliability.md)
// that tests/regression/solver_cases.csv cannot hold: one-axis problems beyond the
// supported range, whose contract is "a valid profile or a clear code" (the answer
// may legitimately differ between compilers), and the multi-axis, path and CLI
// findings. Each case names the harness and what went wrong before the fix.
//
// Every case is checked with the fuzzers' own criteria (tests/fuzz/fuzz_check.hpp):
// the reference checker inside the supported range, validity as at_time evaluates
// it beyond it, and ErrorOutOfRange only where the motion really is beyond it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fuzz/fuzz_check.hpp"
#include "softmotion/softmotion.hpp"

namespace softmotion {
namespace {

struct AxisCase {
  const char* name;
  const char* finding;  ///< what the fuzzer found, before the fix
  AxisProblem problem;
};

AxisProblem row(double p0, double v0, double a0, double pf, double vf, double af, double v_max, double v_min,
                double a_max, double a_min, double j_max) {
  return AxisProblem{{p0, v0, a0}, {pf, vf, af}, {v_max, v_min, a_max, a_min, j_max}};
}

const AxisCase kBeyondRange[] = {
    {"BrakeStateMismatch",
     "fuzz_step1: the brake's end state differed from the profile's integration of the same phases (an unsnapped "
     "acceleration residue, merged phases); after a 1.2e6-s cruise the profile ended 5e-6 off its target",
     row(0, -195.14676837714819, -9138.5200255147774, 3.2855603235542801, 0, 0, 9.827584443013361,
         -916.64970447824271, 9138.5200255147811, -9138.5200255147811, 207.80802642996349)},
    {"FarBrakeBlendDrift",
     "fuzz_step1: a brake overshooting 8e10 left no closed form within 1e-8; the blend's noise jerks (1e-17) "
     "drifted over a 1.3e10-s cruise and ended 3e3 off, as finished",
     row(0, 0, 200.61530555441038, -5.8930002759646264e-05, 0, 0, 6.3744156017829949, -6.3744156017829949,
         53.376709415328058, -1.0000000000000004, 0.049779138846110654)},
    {"MotionBeyondRange",
     "fuzz_step1: stopping from -9.4e5 at 0.25 travels 1.8e12; the blend ended 406 off, as finished",
     row(-0.078026259426228595, -938992.08468538302, -0.089166425972412422, -0.84569854180483994,
         -1.0000000000000001e-15, -0.051455829747989568, 1.0068041365642, -963983.45730335242, 0.25029004694830398,
         -0.25029004694830387, 0.25073013289501128)},
    {"SafetyNetWithoutDuration",
     "fuzz_step1: a motion of 1e8 s; the safety net found no duration and answered error_no_solution",
     row(0.069376856546471119, -127653.67291394902, 2559.9858945858809, 0.06937685654647012, 0,
         1.0000000000000001e-15, 205947.25522305319, -205947.25522305327, 0.0010053901599627597,
         -0.0010053901599627597, 9.8224063959847427)},
    {"BrakeOverflow",
     "fuzz_step1 (UBSan): the brake from a0 = 5.8e6 never entered the limits (its end acceleration carried 6e-10 "
     "of rounding) and its phases overran Brake::t[4]",
     row(0, 16866.491210037198, 5808182.3680110453, -0.11921355184523201, 23038.95657279978, 0, 23038.95657279978, -1,
         9.3561981844418458, -9.3561981844418458, 1000000000)},
};

class BeyondRangeTest : public ::testing::TestWithParam<AxisCase> {};

TEST_P(BeyondRangeTest, ValidProfileOrOutOfRange) {
  const AxisCase& c = GetParam();
  SCOPED_TRACE(c.finding);
  const AxisProblem& p = c.problem;
  ASSERT_TRUE(validate(p).ok()) << describe(validate(p));
  Profile prof;
  DurationSet ds;
  const Result r = solve_min_time(p, prof, &ds);
  if (r == Result::ErrorOutOfRange) {
    EXPECT_TRUE(fuzz::out_of_range_allowed(p)) << "refused although a motion within 1e4 s exists";
    return;
  }
  ASSERT_EQ(r, Result::Finished) << to_string(r);
  EXPECT_EQ(fuzz::profile_problem(prof, p), "");
  EXPECT_EQ(fuzz::duration_set_problem(ds, prof.duration()), "");
}

INSTANTIATE_TEST_SUITE_P(OneAxis, BeyondRangeTest, ::testing::ValuesIn(kBeyondRange),
                         [](const ::testing::TestParamInfo<AxisCase>& c) { return std::string(c.param.name); });

TEST(FuzzRegression, DurationSetKeepsItsOrderWhenTMinIsTheProfileDuration) {
  // fuzz_step1: t_min, set to the returned profile's duration, ended 2 ulps above the
  // start of a blocked interval beginning at the optimum.
  const AxisProblem p = row(-0.030297506116291138, 11169.207866731034, 332.77115265013157, 184424787.96764755,
                            11519.186684871944, 0.66419470511940182, 23038.95657279978, -0.58320305589328114, 1, -1,
                            4.9569700697279719);
  Profile prof;
  DurationSet ds;
  ASSERT_EQ(solve_min_time(p, prof, &ds), Result::Finished);
  EXPECT_EQ(fuzz::duration_set_problem(ds, prof.duration()), "");
  EXPECT_EQ(fuzz::profile_problem(prof, p), "");
}


TEST(FuzzRegression, DiscreteDurationsStayOnTheGridAtLongDurations) {
  // fuzz_sync: at T = 1567 s and a control period of 1e-6 s, "optimal at T" within
  // 1e-9 relative (1.5 periods) kept both axes' optima, off the grid.
  Input<Dynamic> in(2);
  in.current_position << -1000000000000, -999999999999;
  in.current_velocity << -94981.519200022871, -3157.1914226261506;
  in.current_acceleration << 42946.831127292375, 1427.5552550230068;
  in.target_position << -999626405236.88525, -999987581686.55798;
  in.target_velocity << 0, 0;
  in.target_acceleration << 0, 0;
  in.max_velocity << 240837.46220381121, 8005.4517586273705;
  in.max_acceleration << 2430903.2991302428, 80803.372170591319;
  in.max_jerk << 2939.9114556815525, 97.722833971641961;
  in.min_velocity = Eigen::VectorXd(2);
  *in.min_velocity << -408669.58968794497, -13584.20179123243;
  in.min_acceleration = Eigen::VectorXd(2);
  *in.min_acceleration << -2430903.2991302409, -80803.372170591261;
  in.duration_discretization = DurationDiscretization::Discrete;
  in.control_period = 9.9999999999999995e-07;
  Trajectory<Dynamic> t(2);
  ASSERT_EQ(calculate(in, t), Result::Finished);
  for (int i = 0; i < 2; ++i) {
    const double k = t.profile(i).duration() / in.control_period;
    EXPECT_NEAR(k, std::round(k), 1e-6 + 4e-16 * k) << "axis " << i;
  }
}


TEST(SweepRegression, NoneModeStepsPastTheEdgeOfABlockedInterval) {
  // Long sweep (7 axes, seed 20261273516739, case 1082616): with None and a minimum
  // duration inside a velocity axis's blocked interval, step 2 refused the interval's
  // upper edge (8.7752 s) by rounding, and calculate() answered ErrorNoSolution.
  const double rows[7][11] = {{-3.584390986492938,-2.8938812060467551,-1.5049636269936995,-3.584390986492938,0.10363527861045929,-0.6470010813880086,0.53712845047307067,-1.1778347806353886,1.63052531348608,-0.81565267786352613,1.781803285653611},
      {0.88261285317206806,-0.76233184515763541,-2.8928238833381124,-3.8555211548216661,0.57208496831757838,1.0980127461622551,1.9817200167889988,0,1.8885948505102368,-1.9627744491802608,1.3124554176000389},
      {-3.7024861124762518,1.0157122075962643,1.6684268895648424,1.9765259097904639,-0.31608647940192613,0.046001463546666788,1.0281343058150081,-0.92466431075488831,0.86087050967340151,-1.4914819479575496,1.2795521667446148},
      {0.092185614563850216,-2.137622099006399,-0.55038843038310636,0.092185614563850216,0.096840328578909118,0.17332825326945556,0.66673115243587855,-0.66673115243587855,1.1341044299284659,-1.1341044299284659,1.6664959246111801},
      {-0.16860783498417575,-2.8544190940513552,-2.6003185655493786,-0.16860783498417575,-1.4006556672018877,0.67796082727134943,1.6283373747423768,-1.6283373747423768,0.82125249183801252,-0.82125249183801252,1.3260478274419663},
      {3.1992627200490338,1.8192205971617037,3.1491625406475592,3.6239044793690578,0,0,1.6830319130073366,-1.6830319130073366,1.9994358627677424,-1.9994358627677424,1.6254496419900395},
      {-2.8546949691001782,-2.9411582007351234,2.4189296483079872,-2.1792944142651969,-0.52638007342226023,0.32778419930534231,1.2501754155237224,-1.2501754155237224,1.1085748814995755,-1.1085748814995755,0.51589381843485649}};
  Input<7> in;
  in.min_velocity = Eigen::Matrix<double, 7, 1>();
  in.min_acceleration = Eigen::Matrix<double, 7, 1>();
  in.per_axis_control_interface.emplace();
  in.per_axis_control_interface->fill(ControlInterface::Position);
  for (int i = 0; i < 7; ++i) {
    const double* r = rows[i];
    in.current_position[i] = r[0];
    in.current_velocity[i] = r[1];
    in.current_acceleration[i] = r[2];
    in.target_position[i] = r[3];
    in.target_velocity[i] = r[4];
    in.target_acceleration[i] = r[5];
    in.max_velocity[i] = r[6];
    (*in.min_velocity)[i] = r[7];
    in.max_acceleration[i] = r[8];
    (*in.min_acceleration)[i] = r[9];
    in.max_jerk[i] = r[10];
  }
  for (int i : {0, 3, 4}) (*in.per_axis_control_interface)[static_cast<std::size_t>(i)] = ControlInterface::Velocity;
  in.synchronization = Synchronization::None;
  in.minimum_duration = 7.311095;
  Trajectory<7> t;
  Validation v;
  ASSERT_EQ(calculate(in, t, &v), Result::Finished) << describe(v);
  for (int i = 0; i < 7; ++i) EXPECT_GE(t.profile(i).duration(), in.minimum_duration * (1 - 1e-12)) << "axis " << i;
}

}  // namespace
}  // namespace softmotion
