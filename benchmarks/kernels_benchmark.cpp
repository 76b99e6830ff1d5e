/// \file kernels_benchmark.cpp
/// Time per call of the kernels the closed loop spends its time in: M, H, G, all three at once,
/// forward dynamics, one PaperController update, one RK4 plant step, and the whole 10 s paper
/// scenario (the C++ twin of python/twowheel/simulation.py's paper_scenario()); and building a
/// floor profile of n features (linear in n: the fitted complexity is printed) and one height
/// query on a profile of 1e5 features (logarithmic).
///
/// Each kernel runs on a state of the paper scenario's posture with a non-zero velocity, so no
/// term is trivially zero. Results go through benchmark::DoNotOptimize so the compiler cannot
/// drop the work.

#include <benchmark/benchmark.h>

#include "twowheel/control/paper_controller.hpp"
#include "twowheel/model/free_plane_dynamics.hpp"
#include "twowheel/model/integrators.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/simulation/simulator.hpp"
#include "twowheel/terrain/compliant_contact.hpp"
#include "twowheel/terrain/floor_profile.hpp"

#include <Eigen/Cholesky>

namespace {

using twowheel::Vector5;
using State = Eigen::Matrix<double, 10, 1>;

/// The paper scenario's initial posture, rad, with the body tilted 0.05 rad.
Vector5 posture() { return (Vector5() << 0.0, 0.05, 0.8, -1.4, 0.6).finished(); }
/// A moderate velocity, rad/s, so that H is not zero.
Vector5 velocity() { return (Vector5() << 1.5, -0.3, 0.4, 0.2, -0.5).finished(); }

void BM_MassMatrix(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  Vector5 q = posture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    twowheel::Matrix5 m = model.mass_matrix(q);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_MassMatrix);

void BM_CoriolisCentrifugal(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  Vector5 q = posture(), dq = velocity();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(dq);
    Vector5 h = model.coriolis_centrifugal(q, dq);
    benchmark::DoNotOptimize(h);
  }
}
BENCHMARK(BM_CoriolisCentrifugal);

void BM_Gravity(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  Vector5 q = posture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    Vector5 g = model.gravity(q);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_Gravity);

void BM_DynamicsTerms(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  Vector5 q = posture(), dq = velocity();
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(dq);
    twowheel::DynamicsTerms terms = model.dynamics_terms(q, dq);
    benchmark::DoNotOptimize(terms);
  }
}
BENCHMARK(BM_DynamicsTerms);

void BM_ForwardDynamics(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  Vector5 q = posture(), dq = velocity();
  Vector5 tau = (Vector5() << 4.0, 0.0, 1.0, -0.5, 0.2).finished();  // N·m
  double wheel_force = -20.0;                                        // N
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(dq);
    benchmark::DoNotOptimize(tau);
    benchmark::DoNotOptimize(wheel_force);
    Vector5 ddq = model.forward_dynamics(q, dq, tau, wheel_force);
    benchmark::DoNotOptimize(ddq);
  }
}
BENCHMARK(BM_ForwardDynamics);

/// One sample of the paper's controller (observers, balance, wheel, arm COG task, four DOB
/// loops), fed measurements of a slowly moving robot so that its state keeps changing.
void BM_PaperControllerUpdate(benchmark::State& state) {
  const twowheel::PlantParams plant = twowheel::PlantParams::paper();
  twowheel::PaperControllerConfig config;
  config.model = plant.robot;
  twowheel::PaperController controller(config);
  twowheel::Measurement m{0.0, posture(), Vector5::Zero()};
  controller.reset(m);
  const double ts = controller.sample_time();
  long k = 0;
  for (auto _ : state) {
    ++k;
    m.time = static_cast<double>(k % 1000) * ts;  // stays within the balancing phase
    m.q[twowheel::kBody] = 0.05 * std::cos(1e-3 * static_cast<double>(k % 1000));
    m.dq[twowheel::kBody] = -5e-5 * std::sin(1e-3 * static_cast<double>(k % 1000));
    twowheel::Vector4 currents = controller.update(m);
    benchmark::DoNotOptimize(currents);
  }
}
BENCHMARK(BM_PaperControllerUpdate);

/// One RK4 step of the plant over the default plant step (1e-3 s = Ts): four forward-dynamics
/// evaluations with the motors' torques (Kt·clip(I) minus friction) and no contact.
void BM_Rk4PlantStep(benchmark::State& state) {
  const twowheel::PlantParams plant = twowheel::PlantParams::paper();
  const twowheel::RobotModel model(plant.robot);
  const double h = twowheel::SimulationOptions{}.plant_step;
  constexpr int kMotorJoint[4] = {twowheel::kWheel, twowheel::kArm1, twowheel::kArm2,
                                  twowheel::kArm3};
  twowheel::Vector4 currents(3.0, 0.5, -0.5, 0.2);  // A
  const auto derivative = [&](double, const State& s) {
    const Vector5 q = s.head<5>(), dq = s.tail<5>();
    Vector5 tau = Vector5::Zero();
    for (int j = 0; j < 4; ++j) {
      tau[kMotorJoint[j]] = plant.actuators[j].joint_torque(currents[j], dq[kMotorJoint[j]]);
    }
    State ds;
    ds << dq, model.forward_dynamics(q, dq, tau, 0.0);
    return ds;
  };
  State x;
  x << posture(), velocity();
  const State start = x;
  long k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(currents);
    x = twowheel::rk4_step(derivative, 0.0, x, h);
    benchmark::DoNotOptimize(x);
    if (++k % 1000 == 0) x = start;  // keep the state near the posture
  }
}
BENCHMARK(BM_Rk4PlantStep);

/// The whole paper scenario: PlantParams::paper(), the paper's controller on the plant's own
/// model, the spring–damper obstacle of (52)–(53) on the controller's reference from 4.5 s to
/// 5.0 s (ReferenceSpringDamperContact, paper_scenario()'s environment), 10 s at Ts = 1 ms and
/// h = Ts.
/// Reported per scenario, with its real-time factor as a counter.
void BM_PaperScenario10s(benchmark::State& state) {
  const twowheel::PlantParams plant = twowheel::PlantParams::paper();
  twowheel::PaperControllerConfig config;
  config.model = plant.robot;
  twowheel::SimulationOptions options;
  options.duration = 10.0;
  for (auto _ : state) {
    twowheel::PaperController controller(config);
    twowheel::ReferenceSpringDamperContact contact =
        twowheel::ReferenceSpringDamperContact::paper_injection();
    twowheel::SimulationLog log = twowheel::simulate(plant, controller, contact, options);
    benchmark::DoNotOptimize(log.q.data());
    if (log.fell) state.SkipWithError("the robot fell in the paper scenario");
  }
  // Simulated seconds per wall second: kIsRate divides by the measured time.
  state.counters["real_time_factor"] = benchmark::Counter(
      options.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PaperScenario10s)->Unit(benchmark::kMillisecond);

/// A profile of n alternating 1 mm steps up and down, 1 cm apart (the extent limit allows up
/// to 1e5 of them).
twowheel::FloorProfile stepped_floor(int n) {
  twowheel::FloorProfile floor;
  for (int i = 0; i < n; ++i) floor.add_step(0.01 * i, i % 2 == 0 ? 1e-3 : -1e-3);
  return floor;
}

/// Building a profile feature by feature: each add rebuilds only its own pieces.
void BM_FloorProfileBuild(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    twowheel::FloorProfile floor = stepped_floor(n);
    benchmark::DoNotOptimize(floor.pieces().data());
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_FloorProfileBuild)
    ->RangeMultiplier(10)
    ->Range(1000, 100000)
    ->Complexity()
    ->Unit(benchmark::kMillisecond);

/// One height query on a profile of 1e5 features (a bisection over its pieces).
void BM_FloorHeight(benchmark::State& state) {
  const twowheel::FloorProfile floor = stepped_floor(100000);
  double x = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(floor.height(x));
    x = x < 999.0 ? x + 0.37 : 0.0;
  }
}
BENCHMARK(BM_FloorHeight);

// ---- The compliant contact mode (issue 14): its kernels and its whole 10 s paper scenario. ----

/// The free-plane state of the posture above: the axle at rest 2.3 mm into the level floor.
twowheel::Vector7 free_posture() {
  twowheel::Vector7 s;
  s << 0.01, 0.2 - 2.3e-3, posture();
  return s;
}
twowheel::Vector7 free_velocity() {
  twowheel::Vector7 ds;
  ds << 0.3, -0.01, velocity();
  return ds;
}

/// One free-plane acceleration (7,) as the compliant plant takes it: the 4×4 Schur solve, with
/// the sines and cosines of a nearby configuration (an RK4 stage's).
void BM_FreePlaneAcceleration(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  const twowheel::Vector7 ds = free_velocity();
  twowheel::Vector7 force;
  force << 5.0, 230.0, 4.0, 4.0, 1.0, -0.5, 0.2;
  const twowheel::LinkKinematics anchor = model.kinematics(posture());
  Vector5 q = posture();
  q[twowheel::kBody] += 1e-3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    const twowheel::LinkKinematics k = model.kinematics(q, anchor);
    twowheel::Vector7 dds = twowheel::free_plane_acceleration(model, k, ds, force);
    benchmark::DoNotOptimize(dds);
  }
}
BENCHMARK(BM_FreePlaneAcceleration);

/// The same acceleration the way the plant took it before: the 7×7 M, bias and gravity of
/// free_plane_terms (sin and cos at every call) and Eigen's 7×7 Cholesky solve.
void BM_FreePlaneCholeskyReference(benchmark::State& state) {
  const twowheel::RobotModel model(twowheel::PlantParams::paper().robot);
  twowheel::Vector7 s = free_posture();
  const twowheel::Vector7 ds = free_velocity();
  twowheel::Vector7 force;
  force << 5.0, 230.0, 4.0, 4.0, 1.0, -0.5, 0.2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    const twowheel::FreePlaneTerms terms = twowheel::free_plane_terms(model, s, ds);
    twowheel::Vector7 dds = terms.mass_matrix.llt().solve(force - terms.bias - terms.gravity);
    benchmark::DoNotOptimize(dds);
  }
}
BENCHMARK(BM_FreePlaneCholeskyReference);

/// Where BM_CompliantContact evaluates the contact (its argument): the floor and the axle,
/// the wheel at rest pressed 2.3 mm in, rolling at 0.1 m/s (φ̇ 0.45 rad/s: a slip of 10 mm/s).
struct ContactCase {
  const char* label;
  twowheel::FloorProfile floor;
  twowheel::Vector2 centre;  ///< m, the axle
};

/// The carpet crossing's floor (two 1 cm carpets).
twowheel::FloorProfile carpets() {
  twowheel::FloorProfile floor;
  floor.add_step(0.5, 0.01).add_step(0.9, -0.01).add_step(1.3, 0.01).add_step(1.7, -0.01);
  return floor;
}

ContactCase contact_case(int index) {
  const double pressed = 0.2 - 2.3e-3;  // m, the axle's height on the level floor
  switch (index) {
    case 0:  // one stretch of contact on the level floor (no profile pieces)
      return {"level floor", twowheel::FloorProfile(), {0.01, pressed}};
    case 1:  // the tyre against the first carpet's edge and the floor before it: two stretches
      return {"carpet edge", carpets(), {0.44, pressed}};
    default:  // on the first carpet's top, one stretch of a profile piece
      return {"carpet top", carpets(), {0.7, 0.01 + pressed}};
  }
}

/// One CompliantContact::forces call (the 8-node quadrature over each stretch in contact).
void BM_CompliantContact(benchmark::State& state) {
  const ContactCase c = contact_case(static_cast<int>(state.range(0)));
  const twowheel::CompliantContact contact(c.floor, twowheel::ContactParams{}, 0.2);
  twowheel::Vector2 centre = c.centre;
  int stretches = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(centre);
    twowheel::ContactForces f = contact.forces(centre, twowheel::Vector2(0.1, 0.0), 0.45);
    benchmark::DoNotOptimize(f);
    stretches = f.contacts;
  }
  state.SetLabel(c.label);
  state.counters["stretches"] = stretches;
}
BENCHMARK(BM_CompliantContact)->DenseRange(0, 2)->ArgName("case");

/// BM_PaperScenario10s with the compliant contact at its defaults (level floor), and its
/// RK4 steps per second of simulated time as a counter.
void BM_CompliantPaperScenario10s(benchmark::State& state) {
  const twowheel::PlantParams plant = twowheel::PlantParams::paper();
  twowheel::PaperControllerConfig config;
  config.model = plant.robot;
  twowheel::SimulationOptions options;
  options.duration = 10.0;
  options.contact.compliant = true;
  double plant_step = 0.0;
  for (auto _ : state) {
    twowheel::PaperController controller(config);
    twowheel::ReferenceSpringDamperContact contact =
        twowheel::ReferenceSpringDamperContact::paper_injection();
    twowheel::SimulationLog log = twowheel::simulate(plant, controller, contact, options);
    benchmark::DoNotOptimize(log.q.data());
    plant_step = log.plant_step;
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      options.duration * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["rk4_steps_per_s"] = 1.0 / plant_step;
}
BENCHMARK(BM_CompliantPaperScenario10s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
