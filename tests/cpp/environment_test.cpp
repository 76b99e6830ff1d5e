// Environments as parameters: the contact state they act on (read from the floor contact, the
// plant's wheel radius), their run state kept in the run's clone, and runs that share one
// environment and one controller configuration from several threads.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "twowheel/control/paper_controller.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel {
namespace {

// The (52) law at penetration p (m) and rate ṗ (m/s), with the damping ramp.
double contact_law(double p, double rate) {
  if (p <= 0.0) return 0.0;
  return std::min(0.0, -(6000.0 * p + 600.0 * std::min(1.0, p / 1e-3) * rate));
}

TEST(ContactState, LevelFloorPutsTheAxleAtHeightRAndTheFloorPointBelowIt) {
  const ContactState c = ContactState::level(0.25, 2.0, -0.4);
  EXPECT_EQ(c.axle_position, Vector2(0.5, 0.25));
  EXPECT_EQ(c.axle_velocity, Vector2(-0.1, 0.0));
  EXPECT_EQ(c.floor_point, Vector2(0.5, 0.0));
  EXPECT_EQ(c.wheel_radius, 0.25);
  EXPECT_FALSE(c.wedged);
  EXPECT_THROW(ContactState::level(0.0, 0.0, 0.0), std::invalid_argument);
}

TEST(SpringDamperContact, ActsOnTheContactStatesAxleAndWheelRadiusNotOnTheAngles) {
  SpringDamperContact contact(6000.0, 600.0, 0.0, 10.0, 1.0);
  const Vector5 q = Vector5::Zero(), dq = Vector5::Zero();  // the angles say x = 0: ignored
  ContactState c;
  c.axle_position = Vector2(0.752, 0.3);  // front at 0.752 + 0.25 = 1.002: 2 mm in
  c.axle_velocity = Vector2(0.1, 0.0);
  c.wheel_radius = 0.25;
  contact.sample(1.0, q, dq, c);
  EXPECT_NEAR(contact.wheel_force(1.0, q, dq, c), contact_law(0.002, 0.1), 1e-9);
  c.wheel_radius = 0.2;  // a smaller wheel's front is 48 mm short of the surface
  EXPECT_EQ(contact.wheel_force(1.0, q, dq, c), 0.0);
}

TEST(SpringDamperContact, PlacesTheSurfaceAtTheWheelsFrontInItsOwnStateOnly) {
  const SpringDamperContact parameters = SpringDamperContact::paper_injection();
  std::unique_ptr<Environment> run = parameters.clone();
  run->reset();
  const ContactState c = ContactState::level(0.25, 1.48, 0.0);  // axle at x = 0.37 m
  run->sample(4.5, Vector5::Zero(), Vector5::Zero(), c);
  EXPECT_EQ(static_cast<SpringDamperContact&>(*run).placed_surface(), 0.37 + 0.25);
  EXPECT_TRUE(std::isnan(parameters.placed_surface()));  // the parameters never change
  EXPECT_TRUE(std::isnan(parameters.surface()));
  EXPECT_THROW(SpringDamperContact(6000.0, 600.0, 5.0, 4.5), std::invalid_argument);
}

// Records what the run gave it at each sample, into storage its clones share.
class Recorder : public Environment {
 public:
  struct Record {
    double time;
    ContactState contact;
  };
  std::shared_ptr<std::vector<Record>> records = std::make_shared<std::vector<Record>>();
  std::unique_ptr<Environment> clone() const override { return std::make_unique<Recorder>(*this); }
  void sample(double time, const Vector5&, const Vector5&, const ContactState& contact) override {
    records->push_back({time, contact});
  }
  double wheel_force(double, const Vector5&, const Vector5&, const ContactState&) const override {
    return 0.0;
  }
};

struct PaperRun {
  PlantParams plant = PlantParams::paper();
  PaperControllerConfig config;
  SimulationOptions options;
  PaperRun() { config.model = plant.robot; }
  SimulationLog operator()(const Environment& environment,
                           const FloorProfile& floor = FloorProfile()) const {
    PaperController controller(config);
    return simulate(plant, controller, environment, options, floor);
  }
};

// Rigid rolling by name: the claim is about FloorContact's axle on its centre path (a floor with
// features defaults to the compliant contact).
TEST(Simulator, GivesTheEnvironmentTheFloorContactsAxleOnAProfile) {
  PaperRun run;
  // The design before issue 15 drives forward at 0.1 m/s from 2 s onto the ramp; the default's
  // waiting reference climbs a 5 % ramp only slowly (1.0 mm by 6 s: its push while waiting is
  // k_x b = 0.3 m/s²), and this test needs the axle off the level floor.
  run.config = PaperControllerConfig::cart_model_design();
  run.config.model = run.plant.robot;
  run.options.duration = 6.0;
  run.options.contact.compliant = false;
  FloorProfile ramp;
  ramp.add_ramp(0.1, 1.0, 0.05);
  const Recorder recorder;
  const SimulationLog log = run(recorder, ramp);
  ASSERT_FALSE(log.fell || log.left_floor);
  ASSERT_EQ(static_cast<Eigen::Index>(recorder.records->size()), log.samples());
  double highest = 0.0, off_level = 0.0;  // m: climbed, and |x − R (θw + θ0)|
  for (Eigen::Index k = 0; k < log.samples(); ++k) {
    const Recorder::Record& r = (*recorder.records)[static_cast<std::size_t>(k)];
    EXPECT_EQ(r.time, log.time[k]);
    // The very point the simulator logs for the axle, not R (θw + θ0).
    EXPECT_EQ(r.contact.axle_position, log.wheel_centre.row(k).transpose()) << "sample " << k;
    EXPECT_EQ(r.contact.wheel_radius, run.plant.robot.wheel_radius);
    EXPECT_NEAR((r.contact.axle_position - r.contact.floor_point).norm(),
                run.plant.robot.wheel_radius, 1e-12);
    EXPECT_NEAR(r.contact.floor_point.y(), ramp.height(r.contact.floor_point.x()), 1e-12);
    highest = std::max(highest, r.contact.axle_position.y() - run.plant.robot.wheel_radius);
    const double level_x = run.plant.robot.wheel_radius * (log.q(k, kWheel) + log.q(k, kBody));
    off_level = std::max(off_level, std::abs(r.contact.axle_position.x() - level_x));
  }
  // On the ramp the axle is not where the level floor's x = R (θw + θ0) would put it (the
  // re-derivation environments did before): otherwise the test would prove nothing.
  EXPECT_GT(highest, 0.002);
  EXPECT_GT(off_level, 1e-6);
}

TEST(Simulator, LeavesTheCallersEnvironmentUnwrittenAndRunsFromAFreshCopyEachTime) {
  PaperRun run;
  run.options.duration = 5.0;
  const SpringDamperContact contact = SpringDamperContact::paper_injection();
  const SimulationLog first = run(contact);
  EXPECT_TRUE(std::isnan(contact.placed_surface()));
  EXPECT_LT(first.wheel_force.minCoeff(), -1.0) << "the contact never acted";
  const SimulationLog second = run(contact);
  EXPECT_EQ(first.q, second.q);
  EXPECT_EQ(first.wheel_force, second.wheel_force);
}

TEST(ReferenceSpringDamperContact, ForceIsEq52WithDeltaXFromTheReferenceNotTheWheel) {
  ReferenceSpringDamperContact contact(6000.0, 600.0, 4.5, 5.0, 1.0);
  const Vector5 q = Vector5::Zero(), dq = Vector5::Zero();
  ContactState c = ContactState::level(0.25, 0.0, 0.0);  // the wheel at x = 0, at rest: ignored
  for (const double p : {0.0005, 0.002, 0.03}) {         // the reference's front p past x_s = 1 m
    c.reference_position = 1.0 - 0.25 + p;
    c.reference_velocity = 0.1;
    contact.sample(4.7, q, dq, c);
    // (53): Δx = x_env − x^ref = −p, Δẋ = −ẋ^ref; (52) on it, push-only, damping ramped.
    EXPECT_NEAR(contact.wheel_force(4.7, q, dq, c), contact_law(p, 0.1), 1e-9) << p;
    EXPECT_NEAR(contact.force(c.reference_position, 0.1, 0.25, 1.0), contact_law(p, 0.1), 1e-9);
    // Held over the interval: a stage's own contact state does not change it.
    EXPECT_EQ(contact.wheel_force(4.7005, q, dq, ContactState::level(0.25, 9.0, 1.0)),
              contact.wheel_force(4.7, q, dq, c));
  }
  c.reference_position = 0.7;  // the reference 5 cm short of the surface: no force
  contact.sample(4.8, q, dq, c);
  EXPECT_EQ(contact.wheel_force(4.8, q, dq, c), 0.0);
  c.reference_position = 0.8;  // 5 cm in, but outside the window
  contact.sample(5.0, q, dq, c);
  EXPECT_EQ(contact.wheel_force(5.0, q, dq, c), 0.0);
  c.reference_position = 0.76, c.reference_velocity = -0.5;  // leaving fast: never pulls
  contact.sample(4.9, q, dq, c);
  EXPECT_EQ(contact.wheel_force(4.9, q, dq, c), 0.0);
}

TEST(ReferenceSpringDamperContact, PlacesTheSurfaceAtTheReferencesFrontAtStart) {
  const ReferenceSpringDamperContact parameters = ReferenceSpringDamperContact::paper_injection();
  std::unique_ptr<Environment> run = parameters.clone();
  run->reset();
  ContactState c = ContactState::level(0.25, 1.48, 0.0);  // the wheel at x = 0.37 m
  c.reference_position = 0.41, c.reference_velocity = 0.1;
  run->sample(4.5, Vector5::Zero(), Vector5::Zero(), c);
  EXPECT_EQ(static_cast<ReferenceSpringDamperContact&>(*run).placed_surface(), 0.41 + 0.25);
  EXPECT_EQ(run->wheel_force(4.5, Vector5::Zero(), Vector5::Zero(), c), 0.0);
  EXPECT_TRUE(std::isnan(parameters.placed_surface()));
  EXPECT_THROW(ReferenceSpringDamperContact(-1.0, 600.0, 4.5, 5.0), std::invalid_argument);
  EXPECT_THROW(ReferenceSpringDamperContact(6000.0, 600.0, 5.0, 4.5), std::invalid_argument);
}

// A controller that balances nothing and publishes no reference.
class Silent : public Controller {
 public:
  std::unique_ptr<Controller> clone() const override { return std::make_unique<Silent>(*this); }
  double sample_time() const override { return 1e-3; }
  void reset(const Measurement&) override {}
  Vector4 update(const Measurement&) override { return Vector4::Zero(); }
};

TEST(Simulator, AReferenceContactWithAControllerThatPublishesNoReferenceIsAClearError) {
  SimulationOptions options;
  options.duration = 0.2;
  options.initial_q[kBody] = 0.0;  // upright, so it stands long enough to reach the window
  Silent controller;
  const ReferenceSpringDamperContact contact(6000.0, 600.0, 0.1, 0.2);
  try {
    simulate(PlantParams::paper(), controller, contact, options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("t = 0.1 s"), std::string::npos) << message;
    EXPECT_NE(message.find("'wheel_reference_position'"), std::string::npos) << message;
    EXPECT_NE(message.find("SpringDamperContact"), std::string::npos) << message;
  }
}

TEST(Simulator, HandsTheEnvironmentThePaperControllersPublishedReference) {
  PaperRun run;
  run.options.duration = 3.0;
  const Recorder recorder;
  const SimulationLog log = run(recorder);
  const auto index = [&](const char* name) {
    const auto& names = log.signal_names();
    return static_cast<Eigen::Index>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  const Eigen::Index position = index(kReferencePositionSignal);
  const Eigen::Index velocity = index(kReferenceVelocitySignal);
  ASSERT_LT(position, log.controller_signals.cols());
  ASSERT_LT(velocity, log.controller_signals.cols());
  for (Eigen::Index k = 0; k < log.samples(); ++k) {
    const ContactState& c = (*recorder.records)[static_cast<std::size_t>(k)].contact;
    EXPECT_EQ(c.reference_position, log.controller_signals(k, position)) << k;
    EXPECT_EQ(c.reference_velocity, log.controller_signals(k, velocity)) << k;
  }
  // (53)'s x^ref integrates the wheel's acceleration reference: it starts where the wheel is.
  EXPECT_EQ(log.controller_signals(0, position), log.wheel_position[0]);
}

// The same environment without the claim that its force is held over the interval: the run
// asks it at every integrator stage, with the stage's contact state, as before the shortcut.
class AskedAtEveryStage : public Environment {
 public:
  explicit AskedAtEveryStage(const Environment& target) : target_(target.clone()) {}
  AskedAtEveryStage(const AskedAtEveryStage& other)
      : target_(other.target_->clone()), stage_calls_(other.stage_calls_) {}
  std::unique_ptr<Environment> clone() const override {
    return std::make_unique<AskedAtEveryStage>(*this);
  }
  void reset() override { target_->reset(); }
  void sample(double time, const Vector5& q, const Vector5& dq,
              const ContactState& contact) override {
    target_->sample(time, q, dq, contact);
  }
  double wheel_force(double time, const Vector5& q, const Vector5& dq,
                     const ContactState& contact) const override {
    ++*stage_calls_;
    return target_->wheel_force(time, q, dq, contact);
  }
  long stage_calls() const { return *stage_calls_; }

 private:
  std::unique_ptr<Environment> target_;
  std::shared_ptr<long> stage_calls_ = std::make_shared<long>(0);  // shared with the run's clone
};

// Every entry of the two logs the same double (NaN where the other has NaN: the signals a
// controller leaves unwritten).
void expect_same_log(const SimulationLog& a, const SimulationLog& b, const std::string& what) {
  ASSERT_EQ(a.samples(), b.samples()) << what;
  ASSERT_EQ(a.outputs().cols(), b.outputs().cols()) << what;
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  long differing = 0;
  for (Eigen::Index k = 0; k < a.samples(); ++k) {
    differing += !same(a.time[k], b.time[k]);
    for (Eigen::Index i = 0; i < a.states().cols(); ++i)
      differing += !same(a.states()(k, i), b.states()(k, i));
    for (Eigen::Index i = 0; i < a.inputs().cols(); ++i)
      differing += !same(a.inputs()(k, i), b.inputs()(k, i));
    for (Eigen::Index i = 0; i < a.outputs().cols(); ++i)
      differing += !same(a.outputs()(k, i), b.outputs()(k, i));
  }
  EXPECT_EQ(differing, 0) << what;
  EXPECT_EQ(a.fell, b.fell) << what;
  EXPECT_EQ(a.impact_count, b.impact_count) << what;
}

// Environment::force_held_over_interval: the environments that claim it give, asked once a
// sample, the run they give asked at every stage, to the bit; on rigid rolling (level and with
// a step, where the contact's impacts re-evaluate the forces within an interval) and on the
// compliant contact. SpringDamperContact reads the axle at each stage and does not claim it.
TEST(Simulator, AnEnvironmentsForceHeldOverTheIntervalIsWhatEveryStageWouldBeGiven) {
  EXPECT_FALSE(SpringDamperContact::paper_injection().force_held_over_interval());
  const FreeFloor free_floor;
  const ConstantWheelForce push(-3.0, 4.5, 4.8);
  const ReferenceSpringDamperContact obstacle = ReferenceSpringDamperContact::paper_injection();
  FloorProfile step;
  step.add_step(0.12, 0.002);
  struct Case {
    const char* name;
    const Environment& environment;
    bool compliant;
    const FloorProfile& floor;
  };
  const FloorProfile level;
  const Case cases[] = {{"free floor", free_floor, false, level},
                        {"constant force", push, false, level},
                        {"(53) contact", obstacle, false, level},
                        {"(53) contact over a step", obstacle, false, step},
                        {"(53) contact, compliant", obstacle, true, level}};
  for (const Case& c : cases) {
    EXPECT_TRUE(c.environment.force_held_over_interval()) << c.name;
    PaperRun run;
    run.options.duration = 5.2;
    run.options.contact.compliant = c.compliant;
    const SimulationLog held = run(c.environment, c.floor);
    const AskedAtEveryStage asked(c.environment);
    const SimulationLog direct = run(asked, c.floor);
    EXPECT_GT(asked.stage_calls(), 3 * direct.samples()) << c.name << ": not asked at the stages";
    expect_same_log(held, direct, c.name);
    if (&c.environment != &free_floor) {
      EXPECT_LT(held.wheel_force.minCoeff(), -1.0) << c.name << ": the force never acted";
    }
    if (&c.floor == &step) {
      EXPECT_GT(held.impact_count, 0) << c.name << ": no impact";
    }
  }
}

// One environment instance and one plant, options and floor read by four runs at once (each
// with its own copy of one controller): every run is bitwise the serial one.
TEST(Simulator, FourThreadsSharingOneEnvironmentGiveTheSerialResultBitwise) {
  PaperRun run;
  run.options.duration = 6.0;
  run.options.noise.angle_std.setConstant(1e-4);
  run.options.noise.seed = 3;
  const SpringDamperContact contact = SpringDamperContact::paper_injection();
  const PaperController shared(run.config);
  const auto one_run = [&] {
    PaperController own = shared;
    return simulate(run.plant, own, contact, run.options);
  };
  const SimulationLog serial = one_run();
  ASSERT_LT(serial.wheel_force.minCoeff(), -1.0) << "the contact never acted";
  std::vector<SimulationLog> logs(4);
  std::vector<std::thread> threads;
  for (auto& log : logs) threads.emplace_back([&log, &one_run] { log = one_run(); });
  for (auto& thread : threads) thread.join();
  for (const SimulationLog& log : logs) {
    EXPECT_EQ(log.q, serial.q);
    EXPECT_EQ(log.wheel_force, serial.wheel_force);
    EXPECT_EQ(log.currents, serial.currents);
  }
}

}  // namespace
}  // namespace twowheel
