// The paper's controller against the full plant: balance, the printed gains, the reaction
// torque observer on the balancing robot, the force injection, determinism.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "twowheel/control/paper_controller.hpp"
#include "twowheel/simulation/cancel_token.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel {
namespace {

struct ClosedLoopRun {
  PlantParams plant = PlantParams::paper();
  PaperControllerConfig config;
  SimulationOptions options;
  ClosedLoopRun() { config.model = plant.robot; }
  SimulationLog operator()(Environment& environment) const {
    PaperController controller(config);
    return simulate(plant, controller, environment, options);
  }
  SimulationLog operator()() const {
    FreeFloor floor;
    return (*this)(floor);
  }
};

double max_abs_body_angle(const SimulationLog& log, double from, double to = 1e300) {
  double worst = 0.0;
  for (Eigen::Index k = 0; k < log.time.size(); ++k) {
    if (log.time[k] >= from && log.time[k] <= to)
      worst = std::max(worst, std::abs(log.q(k, kBody)));
  }
  return worst;
}

TEST(ClosedLoop, BalancesFromATiltedStartWithinThreeSeconds) {
  ClosedLoopRun run;
  run.config.motion.start_time = INFINITY;  // balance in place only
  run.options.duration = 10.0;
  const SimulationLog log = run();
  ASSERT_FALSE(log.fell);
  const double after_three = max_abs_body_angle(log, 3.0);
  std::printf("max |θ0| over 3–10 s: %.3g rad (from θ0(0) = 0.05)\n", after_three);
  EXPECT_LT(after_three, 1e-3);
}

TEST(ClosedLoop, ThePrintedGainsCannotBalanceTheCorrectedModel) {
  // R·Kpd = 2.1 < g: by the corrected (17) ωn² = (R Kpd − g)/l0 < 0, so the body falls.
  const BalanceGains printed = BalanceGains::paper_printed();
  EXPECT_LT(printed.natural_frequency_squared(0.2, 0.125, 9.81), 0.0);
  ClosedLoopRun run;
  run.config.balance = printed;
  run.config.motion.start_time = INFINITY;
  run.options.duration = 10.0;
  const SimulationLog log = run();
  std::printf("printed gains (Kpd = 10.5, Kvd = 27.2): fell = %d at t = %.3f s\n", log.fell,
              log.fall_time);
  EXPECT_TRUE(log.fell);
  const BalanceGains response = BalanceGains::paper_response(0.2, 0.125, 9.81);
  EXPECT_NEAR(response.kpd, (0.2 * 10.5 + 2 * 9.81) / 0.2,
              1e-9);  // = 108.6: same ωn, corrected (17)
  EXPECT_NEAR(response.kvd, 27.2, 1e-12);
}

struct ObserverRun {
  double steady_relative_error;  // mean estimate over 8–10 s vs the true force
  double rms_error;              // N, over 3–10 s
};

ObserverRun run_with_drag(bool interactive, bool friction) {
  ClosedLoopRun run;
  // The design before issue 15, which cruises at 0.1 m/s against the drag, so friction
  // matters. The default's waiting reference (error clamped at b = 0.3 m, k_x b = 0.3 m/s²)
  // asks at most for about the lean the 10 N takes, and it creeps at 0.015 m/s over 8–10 s,
  // where friction is a fraction of the drag (docs/controller.md, "Motion").
  run.config = PaperControllerConfig::cart_model_design();
  run.config.model = run.plant.robot;
  run.config.motion.start_time = 1.0;
  run.config.rtob_interactive_torque = interactive;
  if (!friction) run.config.rtob_friction = JointFriction{};
  run.options.duration = 10.0;
  ConstantWheelForce drag(-10.0, 3.0);
  const SimulationLog log = run(drag);
  EXPECT_FALSE(log.fell);
  double steady = 0.0, squares = 0.0;
  int n_steady = 0, n_all = 0;
  const SimulationLog::Vector environment_force = log.signal("environment_force_estimate");
  for (Eigen::Index k = 0; k < log.time.size(); ++k) {
    // −F_env is the RTOB's estimate of the force on the wheel.
    const double estimate = -environment_force[k];
    if (log.time[k] >= 8.0) steady += estimate, ++n_steady;
    if (log.time[k] >= 3.0) {
      squares += (estimate - log.wheel_force[k]) * (estimate - log.wheel_force[k]);
      ++n_all;
    }
  }
  return ObserverRun{steady / n_steady / -10.0 - 1.0, std::sqrt(squares / n_all)};
}

TEST(ReactionTorqueObserver, EstimatesAKnownForceOnTheBalancingRobot) {
  const ObserverRun full = run_with_drag(true, true);
  const ObserverRun no_interactive = run_with_drag(false, true);
  const ObserverRun no_friction = run_with_drag(true, false);
  std::printf(
      "10 N drag on the cruising robot: steady error %.2e (full), %.3f (no τ_int), %.2f "
      "(no friction); RMS over 3–10 s %.3f N, %.3f N, %.2f N\n",
      full.steady_relative_error, no_interactive.steady_relative_error,
      no_friction.steady_relative_error, full.rms_error, no_interactive.rms_error,
      no_friction.rms_error);
  EXPECT_LT(std::abs(full.steady_relative_error), 0.02);
  // Cruising steadily, the interactive torque on the wheel joint vanishes (no acceleration,
  // G[θw] = 0), so leaving it out shows in the transients after the drag starts, not at the end.
  EXPECT_GT(no_interactive.rms_error, 3.0 * full.rms_error);
  EXPECT_GT(std::abs(no_friction.steady_relative_error), 1.0);
  EXPECT_GT(no_friction.rms_error, 10.0 * full.rms_error);
}

double steady_cog_error(bool projector, bool observer) {
  ClosedLoopRun run;
  run.config.motion.start_time = INFINITY;
  run.config.arm.null_stiffness = 25.0;  // a posture pull that conflicts with the COG task
  run.config.arm.project_null_space = projector;
  run.config.arm.use_workspace_observer = observer;
  run.options.duration = 6.0;
  const SimulationLog log = run();
  EXPECT_FALSE(log.fell);
  const SimulationLog::Vector command_x = log.signal("cog_command_x"),
                              command_z = log.signal("cog_command_z");
  double worst = 0.0;
  for (Eigen::Index k = 0; k < log.time.size(); ++k) {
    const Eigen::RowVector2d command(command_x[k], command_z[k]);
    if (log.time[k] >= 4.0) worst = std::max(worst, (log.arm_cog.row(k) - command).norm());
  }
  return worst;
}

TEST(ClosedLoop, TheArmHoldsItsCogWhileTheBodyBalances) {
  const double both = steady_cog_error(true, true);
  const double observer_only = steady_cog_error(false, true);
  const double projector_only = steady_cog_error(true, false);
  const double neither = steady_cog_error(false, false);
  std::printf(
      "steady COG error (4–6 s): %.2e m (projector + observer), %.2e (observer only), "
      "%.2e (projector only), %.2e (neither)\n",
      both, observer_only, projector_only, neither);
  EXPECT_LT(both, 1e-3);
  EXPECT_LT(observer_only, 1e-3);  // the observer absorbs the un-projected null motion
  EXPECT_LT(projector_only, 1e-3);
  EXPECT_GT(neither, 1e-3);  // without both, the posture pull leaks into the task
}

TEST(ClosedLoop, FollowsAStraightLineOnceBalanced) {
  ClosedLoopRun run;
  run.config.motion.distance = 0.5;  // from 2 s: 0.1 m/s, stop after 0.5 m
  run.options.duration = 15.0;
  const SimulationLog log = run();
  ASSERT_FALSE(log.fell);
  const double r = run.plant.robot.wheel_radius;
  const Eigen::Index start = 2000, end = log.time.size() - 1;
  const double travel = r * (log.q(end, kWheel) + log.q(end, kBody)) -
                        r * (log.q(start, kWheel) + log.q(start, kBody));
  const SimulationLog::Vector reference = log.signal("reference_position");
  double worst = 0.0;
  for (Eigen::Index k = start; k <= end; ++k) {
    worst = std::max(worst, std::abs(reference[k] - r * (log.q(k, kWheel) + log.q(k, kBody))));
  }
  std::printf("0.5 m line: travelled %.4f m by 15 s, largest tracking error %.4f m\n", travel,
              worst);
  EXPECT_NEAR(travel, 0.5, 0.01);
  EXPECT_LT(worst, 0.07);
}

TEST(ClosedLoop, SurvivesThePaperForceInjection) {
  ClosedLoopRun run;
  SpringDamperContact contact = SpringDamperContact::paper_injection();
  const SimulationLog log = run(contact);
  ASSERT_FALSE(log.fell);
  double peak_force = 0.0;
  for (Eigen::Index k = 0; k < log.time.size(); ++k)
    peak_force = std::min(peak_force, log.wheel_force[k]);
  std::printf("force injection: peak contact force %.1f N, peak |θ0| after 4.5 s %.4f rad\n",
              peak_force, max_abs_body_angle(log, 4.5));
  EXPECT_LT(peak_force, -10.0) << "the wheel never pressed on the obstacle";
}

// A claim of the design before issue 15, which is cruising steadily when it meets the wall; the
// default is still in the start's slow transient then (θ0 = 1.1e-3 rad) and is held to its
// cruise value instead (test_controller_realism.py,
// test_after_the_contact_the_body_returns_to_its_cruise_within_five_seconds).
TEST(ClosedLoop, TheCartModelDesignsPassiveAngleReturnsToItsValueBeforeContact) {
  ClosedLoopRun run;
  run.config = PaperControllerConfig::cart_model_design();
  run.config.model = run.plant.robot;
  run.options.duration = 15.0;
  SpringDamperContact contact = SpringDamperContact::paper_injection();
  const SimulationLog log = run(contact);
  ASSERT_FALSE(log.fell);
  double before = 0.0;
  int n = 0;
  for (Eigen::Index k = 0; k < log.time.size(); ++k) {
    if (log.time[k] >= 4.4 && log.time[k] < 4.5) before += log.q(k, kBody), ++n;
  }
  before /= n;
  double last_outside = 5.0;  // the last time after the contact that |θ0 − before| >= 1e-3
  for (Eigen::Index k = 0; k < log.time.size(); ++k) {
    if (log.time[k] >= 5.0 && std::abs(log.q(k, kBody) - before) >= 1e-3)
      last_outside = log.time[k];
  }
  std::printf("θ0 before contact %.2e rad; within 1e-3 rad of it for good from t = %.2f s\n",
              before, last_outside);
  EXPECT_LT(last_outside, 12.0);
}

// The default plant step h = Ts = 1 ms against h/2, h/4, h/8 on the wall variant of the paper
// scenario (10 s, the contact on the wheel's position). Measured (max over the 10 s and the five
// coordinates; the numbers this test prints):
//   1 ms → 0.5 ms: |Δq| 8.6e-6 rad, |Δθ0| 3.6e-6 rad, |ΔF| 0.21 mN;
//   0.5 → 0.25 ms: 1.5e-6 rad; 0.25 → 0.125 ms: 1.9e-7 rad.
// Successive ratios 5.6 and 8.3, not RK4's 16: the plant is not smooth everywhere. The contact
// force is continuous but kinks (its time derivative jumps) where the damping ramp ends at 1 mm
// and where the push-only clip lets go at 4.62 s; a step containing a kink has a local error
// O(h²), so that part converges at second order (ratio 4; θw, which the contact moves, shrinks
// by 6.2, 5.6, 5.5). And in the recovery (first 0.3 s) the joints' velocities reverse so fast
// that they cross the smoothed Coulomb friction's band (tanh, ±0.01 rad/s) in 0.25–1.1 ms, which
// a 1 ms step does not resolve (before the contact, θw and θ1's changes shrink by only 1.8 and
// 2.6 from the first halving to the second, then by 45 and 18). So the test asserts
// what these allow: every halving shrinks the change by at least 4 (at least second order; an
// error of first order, e.g. a force held over a sample or a step-unaligned switch in time,
// gives 2 and fails). With ratios ≥ 4 the changes are a geometric series and the default's
// distance from the converged trajectory is at most (1 + 1/4 + 1/16 + …)·|Δq| = (4/3)·|Δq|
// = 1.1e-5 rad. The bound: one count of a 17-bit absolute
// encoder (2¹⁷ counts per turn, common on servo joints), 2π/2¹⁷ = 4.8e-5 rad. A 2000-line
// quadrature wheel encoder's count is 7.9e-4 rad, and scenarios/conventional_pd_drag.toml's
// inclination noise is 1e-4 rad: the 1 ms step's error is below what such sensors resolve.
// The wall variant of the paper scenario (paper_scenario("wall")); the paper scenario itself,
// (53) on the reference, is test_simulation.py's (within two counts on the wheel, one elsewhere).
TEST(Simulator, TheDefaultPlantStepIsWithinAnEncoderCountOfConvergedAndTheErrorShrinksWithTheStep) {
  const double h = SimulationOptions{}.plant_step;
  EXPECT_EQ(h, 1e-3);  // the numbers above are for this default
  std::vector<SimulationLog> logs;
  for (double step : {h, h / 2, h / 4, h / 8}) {
    ClosedLoopRun run;
    run.options.plant_step = step;
    SpringDamperContact contact = SpringDamperContact::paper_injection();
    logs.push_back(run(contact));
    ASSERT_FALSE(logs.back().fell);
    ASSERT_EQ(logs.back().time.size(), logs.front().time.size());
  }
  std::vector<double> change;
  for (std::size_t i = 0; i + 1 < logs.size(); ++i) {
    const SimulationLog &a = logs[i], &b = logs[i + 1];
    change.push_back((a.q - b.q).cwiseAbs().maxCoeff());
    std::printf("plant step %.4g s → %.4g s: max |Δq| %.3g rad, |Δθ0| %.3g rad, |ΔF| %.3g N\n",
                a.plant_step, b.plant_step, change.back(),
                (a.q.col(kBody) - b.q.col(kBody)).cwiseAbs().maxCoeff(),
                (a.wheel_force - b.wheel_force).cwiseAbs().maxCoeff());
  }
  for (std::size_t i = 0; i + 1 < change.size(); ++i) {
    std::printf("ratio of successive changes: %.1f\n", change[i] / change[i + 1]);
    EXPECT_GT(change[i] / change[i + 1], 4.0)
        << "halving " << i << ": not converging at second order";
  }
  const double encoder_count = 2 * 3.14159265358979323846 / (1 << 17);
  EXPECT_LT(4.0 / 3.0 * change[0], encoder_count);
}

// The log's columns are views into one buffer: a copy owns its own, a move hands the buffer
// over (the source left empty), and truncation keeps the first samples in place.
TEST(SimulationLog, CopiesDeepMovesTheBufferAndTruncatesInPlace) {
  ClosedLoopRun run;
  run.options.duration = 0.5;
  SimulationLog log = run();
  ASSERT_EQ(log.samples(), 501);
  SimulationLog copy = log;
  copy.q(10, 1) = 123.0;
  EXPECT_NE(log.q(10, 1), 123.0);
  EXPECT_EQ(copy.signal("cog_command_z")[500], log.signal("cog_command_z")[500]);
  EXPECT_EQ(copy.fell, log.fell);
  const double* buffer = log.time.data();
  SimulationLog moved = std::move(log);
  EXPECT_EQ(moved.time.data(), buffer);
  EXPECT_EQ(log.samples(), 0);  // NOLINT(bugprone-use-after-move): the state is specified
  const double last = moved.signal("pendulum_angle")[199];
  moved.truncate(200);
  EXPECT_EQ(moved.samples(), 200);
  EXPECT_EQ(moved.q.rows(), 200);
  EXPECT_EQ(moved.signal("pendulum_angle")[199], last);
  EXPECT_THROW(moved.truncate(201), std::invalid_argument);
  copy = moved;
  EXPECT_EQ(copy.samples(), 200);
  EXPECT_EQ(copy.time.data() == moved.time.data(), false);
}

TEST(Simulator, SameScenarioAndSeedGiveBitwiseTheSameLog) {
  ClosedLoopRun run;
  run.options.duration = 2.0;
  run.options.noise.angle_std = Vector5::Constant(1e-4);
  run.options.noise.rate_std = Vector5::Constant(1e-3);
  run.options.noise.seed = 42;
  const SimulationLog a = run(), b = run();
  ASSERT_EQ(a.time.size(), b.time.size());
  EXPECT_TRUE((a.q.array() == b.q.array()).all());
  EXPECT_TRUE((a.currents.array() == b.currents.array()).all());
  EXPECT_TRUE((a.measured_dq.array() == b.measured_dq.array()).all());
  run.options.noise.seed = 43;
  const SimulationLog c = run();
  EXPECT_FALSE((a.measured_dq.array() == c.measured_dq.array()).all());
}

// Bitwise equality of two logs' channels (NaN is a value too: the signals not written).
bool bitwise_equal(const SimulationLog::Table& a, const SimulationLog::Table& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      if (std::memcmp(&a(i, j), &b(i, j), sizeof(double)) != 0) return false;
    }
  }
  return true;
}

// A controller whose state is the calls it has had, logged as its one signal: updates.
class CountingController : public Controller {
 public:
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<CountingController>(*this);
  }
  double sample_time() const override { return 1e-3; }
  void reset(const Measurement&) override { ++resets; }
  Vector4 update(const Measurement&) override {
    ++updates;
    return Vector4::Zero();
  }
  std::vector<std::string> signal_names() const override { return {"updates"}; }
  void write_signals(SignalValues values) const override {
    values[0] = static_cast<double>(updates);
  }
  long resets = 0, updates = 0;
};

// The run owns its controller as it owns its environment: it runs a clone, so one controller
// object gives the same run twice and is, after both, as it was before (never reset or updated).
TEST(Simulator, RunsItsOwnCloneOfTheControllerAndLeavesTheCallersUntouched) {
  ClosedLoopRun run;
  run.options.duration = 1.0;
  run.options.noise.angle_std = Vector5::Constant(1e-4);
  run.options.noise.seed = 7;
  const PaperController controller(run.config);
  const SimulationLog first = simulate(run.plant, controller, FreeFloor(), run.options);
  const SimulationLog second = simulate(run.plant, controller, FreeFloor(), run.options);
  ASSERT_EQ(first.samples(), 1001);
  EXPECT_TRUE(bitwise_equal(first.states(), second.states()));
  EXPECT_TRUE(bitwise_equal(first.inputs(), second.inputs()));
  EXPECT_TRUE(bitwise_equal(first.outputs(), second.outputs()));
  // The caller's PaperController never ran an update: its signals are still all NaN, as before
  // the first update (paper_controller.hpp), where the run's copy logged numbers.
  Eigen::VectorXd signals = Eigen::VectorXd::Zero(first.signal_count());
  controller.write_signals(signals);
  EXPECT_TRUE(signals.array().isNaN().all()) << signals.transpose();
  EXPECT_FALSE(std::isnan(first.signal("body_angle_command")[first.samples() - 1]));

  CountingController counting;
  run.options.duration = 0.1;
  const SimulationLog counted = simulate(run.plant, counting, FreeFloor(), run.options);
  EXPECT_EQ(counted.signal("updates")[counted.samples() - 1], 101.0);  // the clone's count
  EXPECT_EQ(counting.resets, 0);
  EXPECT_EQ(counting.updates, 0);
  const SimulationLog again = simulate(run.plant, counting, FreeFloor(), run.options);
  EXPECT_EQ(again.signal("updates")[again.samples() - 1], 101.0);  // a clone of an unrun one
}

// plant_step is the largest step: an interval of Ts = 1 ms takes ⌈Ts / plant_step⌉ equal steps.
// The motors' torques are computed once a sample from the held currents (the stages subtract
// each joint's friction from them): the logged ones are ActuatorParams::motor_torque of the
// logged currents, to the bit, at every sample of a run whose wheel current saturates.
TEST(Simulator, TheMotorsTorquesAreThoseOfTheHeldCurrents) {
  ClosedLoopRun run;
  run.options.duration = 3.0;
  run.plant.actuators[0].current_limit = 2.0;  // the start's balancing asks for more
  const SimulationLog log = run();
  int saturated = 0;
  for (Eigen::Index k = 0; k < log.samples(); ++k) {
    for (int j = 0; j < 4; ++j) {
      ASSERT_EQ(log.motor_torques(k, j), run.plant.actuators[j].motor_torque(log.currents(k, j)))
          << "sample " << k << ", motor " << j;
    }
    saturated += std::abs(log.currents(k, 0)) > 2.0;
  }
  EXPECT_GT(saturated, 0) << "the current limit never cut the torque";
}

TEST(Simulator, ThePlantStepIsTheLargestStepThatSplitsTheSampleEvenly) {
  for (const auto& [requested, taken] : {std::pair{3e-4, 2.5e-4}, std::pair{2.5e-4, 2.5e-4},
                                         std::pair{2e-3, 1e-3}, std::pair{0.4e-3, 1e-3 / 3}}) {
    ClosedLoopRun run;
    run.options.duration = 0.01;
    run.options.plant_step = requested;
    EXPECT_DOUBLE_EQ(run().plant_step, taken) << "plant_step " << requested;
  }
  ClosedLoopRun tiny;
  tiny.options.plant_step = 1e-12;
  try {
    tiny();
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("plant_step must be >= sample_time / 1e+06"),
              std::string::npos)
        << e.what();
  }
}

TEST(Simulator, AFallEndsTheRunAndIsReported) {
  ClosedLoopRun run;
  // Beyond recovery with a weak wheel motor. (With the paper's 60 N·m the controller swings
  // the body back so hard that the wheel would leave the floor first: another outcome.)
  run.options.initial_q[kBody] = 0.6;
  run.plant.actuators[0].current_limit = 3.0;
  run.options.duration = 5.0;
  const SimulationLog log = run();
  EXPECT_FALSE(log.left_floor);
  EXPECT_TRUE(log.fell);
  EXPECT_TRUE(std::isfinite(log.fall_time));
  EXPECT_EQ(log.time.size(), static_cast<Eigen::Index>(std::lround(log.fall_time / 1e-3)) + 1);
  EXPECT_GT(std::abs(log.q(log.time.size() - 1, kBody)), run.options.fall_angle);
}

TEST(Simulator, AWheelThatWouldLeaveTheFloorEndsTheRunAndIsReported) {
  ClosedLoopRun run;
  run.options.initial_q[kBody] = 0.6;  // the full motor swings the body back violently
  run.options.duration = 5.0;
  const SimulationLog log = run();
  ASSERT_TRUE(log.left_floor);
  EXPECT_FALSE(log.fell);
  const Eigen::Index last = log.time.size() - 1;
  EXPECT_DOUBLE_EQ(log.time[last], log.left_floor_time);
  EXPECT_LT(log.floor_normal_force[last], 0.0);
  EXPECT_GT(log.floor_normal_force.head(last).minCoeff(), 0.0);
  // Until then the floor carried the weight on average over the samples (the vertical
  // momentum changes little): a check of the reaction's scale, not only of its sign.
  const double weight = RobotModel(run.plant.robot).total_mass() * run.plant.robot.gravity;
  EXPECT_NEAR(log.floor_normal_force[0], weight, 0.5 * weight);
}

// A step placed far beyond where the robot goes leaves the run bitwise the same as the flat
// floor's until the end: the terrain code adds nothing where the floor is level. Rigid rolling
// by name (the claim is about its centre path; a floor with features defaults to the
// compliant contact).
TEST(Simulator, ALevelStretchOfAProfileGivesTheFlatFloorsRun) {
  ClosedLoopRun run;
  run.options.duration = 3.0;
  run.options.contact.compliant = false;
  SpringDamperContact flat_env = SpringDamperContact::paper_injection();
  SpringDamperContact profile_env = SpringDamperContact::paper_injection();
  PaperController a(run.config), b(run.config);
  const SimulationLog flat = simulate(run.plant, a, flat_env, run.options);
  FloorProfile far;
  far.add_step(50.0, 0.05);
  const SimulationLog profiled = simulate(run.plant, b, profile_env, run.options, far);
  ASSERT_EQ(flat.time.size(), profiled.time.size());
  EXPECT_LE((flat.q - profiled.q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((flat.floor_force - profiled.floor_force).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace twowheel

namespace twowheel {
namespace {

// A run's log and its steps are checked before they are taken: 1e5 s at 1 ms would log 50.4 GB,
// and a 1 ns plant step would take 1e10 RK4 steps (about three hours), each refused naming the
// option to change and what it would have cost.
TEST(Simulator, RefusesARunTooLargeToLogOrToStepBeforeStartingIt) {
  const PlantParams plant = PlantParams::paper();
  PaperControllerConfig config;
  config.model = plant.robot;
  SimulationOptions options;
  options.duration = 1e5;
  PaperController controller(config);
  try {
    simulate(plant, controller, FreeFloor(), options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(
        message.find(
            "duration = 1e+05 s at sample_time = 0.001 s logs 100000001 samples of 63 values"),
        std::string::npos)
        << message;
    EXPECT_NE(message.find("50.4 GB, more than the 4 GB a run may log"), std::string::npos)
        << message;
  }
  options.duration = 10.0;
  options.plant_step = 1e-9;
  try {
    simulate(plant, controller, FreeFloor(), options);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("plant_step = 1e-09 s over duration = 10 s takes 1.0001e+10 RK4 steps"),
              std::string::npos)
        << message;
  }
  // Just inside both bounds the check lets the run through (it ends at the first sample: the
  // robot starts past a tiny fall angle).
  options.plant_step = 1e-3;
  options.duration = 3000.0;
  options.fall_angle = 1e-3;
  EXPECT_TRUE(simulate(plant, controller, FreeFloor(), options).fell);
}

// The interrupt check runs once per kInterruptInterval plant steps of the run, whatever the
// number of substeps per sample, and an exception it throws ends the run there.
TEST(Simulator, AsksWhetherToStopOncePerFixedNumberOfPlantStepsAndStopsWhenTold) {
  struct Stop {};
  for (const auto& [plant_step, steps_per_sample] :
       {std::pair{5e-4, 2L}, std::pair{1e-3 / 3, 3L}, std::pair{1e-5, 100L}}) {
    ClosedLoopRun run;
    run.options.duration = 1.0;
    run.options.plant_step = plant_step;
    PaperController controller(run.config);
    long calls = 0;
    const SimulationLog log = simulate(run.plant, controller, FreeFloor(), run.options,
                                       FloorProfile(), nullptr, [&calls] { ++calls; });
    const long steps = (log.time.size() - 1) * steps_per_sample;  // no step after the last sample
    EXPECT_EQ(calls, steps / kInterruptInterval) << "plant_step " << plant_step;

    PaperController again(run.config);
    long asked = 0;
    EXPECT_THROW(simulate(run.plant, again, FreeFloor(), run.options, FloorProfile(), nullptr,
                          [&asked] {
                            if (++asked == 3) throw Stop{};
                          }),
                 Stop);
    EXPECT_EQ(asked, 3);
  }
}

// A CancelToken's copies share its flag: the run holding a copy stops when the original is set.
TEST(Simulator, ACancelTokenSetElsewhereStopsTheRunHoldingACopyWithRunCancelled) {
  ClosedLoopRun run;
  run.options.duration = 1.0;
  CancelToken token;
  const CancelToken held = token;
  PaperController controller(run.config);
  EXPECT_NO_THROW(simulate(run.plant, controller, FreeFloor(), run.options, FloorProfile(), nullptr,
                           [held] { held.throw_if_cancelled(); }));
  token.cancel();
  EXPECT_TRUE(held.cancelled());
  PaperController again(run.config);
  EXPECT_THROW(simulate(run.plant, again, FreeFloor(), run.options, FloorProfile(), nullptr,
                        [held] { held.throw_if_cancelled(); }),
               RunCancelled);
}

// Issue 15: the default is the design on the corrected model, and the designs before it stay
// by name, differing only in the designed parts.
TEST(PaperController, TheAutomaticNominalInertiaIsWhatEachMotorFeelsWithTheOtherJointsFree) {
  // Mn_j = 0 asks for the inertia motor j drives with every other joint free, at the initial
  // arm posture and an upright body. Measured here as a physical response, not by inverting M:
  // a torque τ at joint j alone, from rest, changes q̈_j by τ·(M⁻¹)_jj, so Mn_j = τ / Δq̈_j.
  const PlantParams plant = PlantParams::paper();
  PaperControllerConfig config;
  config.model = plant.robot;
  Measurement start;
  start.q = SimulationOptions{}.initial_q;  // the paper scenario's (0, 0.05, 0.8, -1.4, 0.6)
  PaperController automatic(config);
  automatic.reset(start);
  const RobotModel model(plant.robot);
  Vector5 upright = start.q;
  upright[kBody] = 0.0;
  const Vector5 at_rest = Vector5::Zero();
  const Vector5 unloaded = model.forward_dynamics(upright, at_rest, Vector5::Zero(), 0.0);
  const int motor_joint[4] = {kWheel, kArm1, kArm2, kArm3};
  for (int j = 0; j < 4; ++j) {
    const double torque = 1.0;  // N·m
    const Vector5 pushed =
        model.forward_dynamics(upright, at_rest, torque * Vector5::Unit(motor_joint[j]), 0.0);
    const double felt = torque / (pushed[motor_joint[j]] - unloaded[motor_joint[j]]);
    EXPECT_NEAR(automatic.nominal_inertias()[j], felt, 1e-9 * felt) << "motor " << j;
  }
  // The value docs/errata.md quotes for the wheel: rotor 0.5 kg·m² and the robot it turns.
  EXPECT_NEAR(automatic.nominal_inertias()[0], 0.578, 5e-4);
  // A value given is used as given, and leaves the other motors automatic.
  config.nominal_inertias = {{0.6, 0.0, 0.0, 0.0}};
  PaperController given(config);
  given.reset(start);
  EXPECT_EQ(given.nominal_inertias()[0], 0.6);
  for (int j = 1; j < 4; ++j)
    EXPECT_EQ(given.nominal_inertias()[j], automatic.nominal_inertias()[j]);
}

TEST(PaperControllerConfig, TheDefaultIsTheRobotDesignAndTheDesignsBeforeAreNamed) {
  const PaperControllerConfig fallback, robot = PaperControllerConfig::robot_design();
  const PaperControllerConfig cart = PaperControllerConfig::cart_model_design();
  const PaperControllerConfig printed = PaperControllerConfig::paper_printed();
  EXPECT_EQ(fallback.balance.kpd, BalanceGains::robot_default().kpd);
  EXPECT_EQ(fallback.balance.kvd, robot.balance.kvd);
  EXPECT_TRUE(fallback.pseudo_differentiation && fallback.wheel_reaction_lean);
  EXPECT_EQ(fallback.motion_gains.max_acceleration, 0.3);
  EXPECT_EQ(fallback.motion_gains.tracking_error_bound, 0.3);
  EXPECT_EQ(fallback.obstacle_reference, ObstacleReference::acceleration);
  const BalanceGains cart_gains = BalanceGains::default_design(0.2, 0.125, 9.81);
  EXPECT_EQ(cart.balance.kpd, cart_gains.kpd);
  EXPECT_EQ(cart.balance.kvd, cart_gains.kvd);
  EXPECT_FALSE(cart.pseudo_differentiation || cart.wheel_reaction_lean);
  EXPECT_EQ(cart.motion_gains.max_acceleration, 1.0);
  EXPECT_TRUE(std::isinf(cart.motion_gains.tracking_error_bound));
  EXPECT_EQ(printed.balance.kpd, 10.5);
  EXPECT_EQ(printed.balance.kvd, 27.2);
  EXPECT_EQ(printed.motion_gains.position_gain, cart.motion_gains.position_gain);
  EXPECT_EQ(std::string(to_string(ObstacleReference::motion)), "motion");
  EXPECT_EQ(obstacle_reference_from_string("compliance", "obstacle_reference"),
            ObstacleReference::compliance);
  try {
    obstacle_reference_from_string("wheel", "obstacle_reference");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("obstacle_reference must be"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("'wheel'"), std::string::npos);
  }
}

}  // namespace
}  // namespace twowheel
