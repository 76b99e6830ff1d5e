// The dynamics, the fixed-size integrator step, the plant's step on a floor and the paper
// controller's update allocate no heap memory; a simulation allocates its log up front.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "twowheel/control/paper_controller.hpp"
#include "twowheel/model/integrators.hpp"
#include "twowheel/model/robot_model.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/simulation/simulator.hpp"
#include "twowheel/terrain/floor_contact.hpp"

namespace twowheel {
namespace {

using testing::AllocationCounter;

TEST(NoAllocation, TheCounterSeesAnAllocation) {
  if (!AllocationCounter::supported()) GTEST_SKIP() << "malloc cannot be counted here";
  const AllocationCounter counter;
  std::vector<double> v(100);
  v[0] = 1.0;
  EXPECT_GE(counter.count(), 1u);
  const Eigen::VectorXd dynamic = Eigen::VectorXd::Ones(50);
  EXPECT_GE(counter.count(), 2u) << dynamic.sum();
}

TEST(NoAllocation, DynamicsAndRk4StepAllocateNothing) {
  if (!AllocationCounter::supported()) GTEST_SKIP() << "malloc cannot be counted here";
  const RobotModel model;
  using State = Eigen::Matrix<double, 10, 1>;
  const auto f = [&model](double, const State& x) {
    State dx;
    dx << x.tail<5>(), model.forward_dynamics(x.head<5>(), x.tail<5>(), Vector5::Zero(), 3.0);
    return dx;
  };
  State x = State::Zero();
  x[1] = 0.1;
  Vector5 q = x.head<5>(), dq = Vector5::Constant(0.3);
  double sink = 0.0;
  const AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    x = rk4_step(f, k * 1e-3, x, 1e-3);
    sink += model.mass_matrix(q).sum() + model.coriolis_centrifugal(q, dq).sum() +
            model.gravity(q).sum() + model.inverse_dynamics(q, dq, dq).sum() +
            model.kinetic_energy(q, dq) + model.potential_energy(q) + model.cog(q).sum() +
            model.mass_positions(q).sum() + model.dynamics_terms(q, dq).gravity.sum();
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink + x.sum()));
}

TEST(NoAllocation, KinematicsOverloadsAllocateNothing) {
  if (!AllocationCounter::supported()) GTEST_SKIP() << "malloc cannot be counted here";
  const RobotModel model;
  const Vector5 q = (Vector5() << 0.1, 0.05, 0.8, -1.4, 0.6).finished(),
                dq = Vector5::Constant(0.3);
  double sink = 0.0;
  const AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    const LinkKinematics at = model.kinematics(q);
    const LinkKinematics near = model.kinematics(q + 1e-4 * dq, at);
    sink += model.forward_dynamics(near, dq, Vector5::Zero(), 1.0).sum() +
            model.interactive_torque(at, dq, dq, kWheel, 1.0) + model.arm_cog(at).sum() +
            model.arm_cog_jacobian(at).sum() + model.floor_reaction(at, dq, dq, 0.0).normal;
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

// The plant's step as the simulator takes it (through FloorContact, on a floor with a step, so
// the crossing search runs) and the controller's update, over 0.5 s of the paper scenario.
TEST(NoAllocation, ControllerUpdateAndPlantStepAllocateNothing) {
  if (!AllocationCounter::supported()) GTEST_SKIP() << "malloc cannot be counted here";
  const PlantParams plant = PlantParams::paper();
  const RobotModel model(plant.robot);
  PaperControllerConfig config;
  config.model = plant.robot;
  PaperController controller(config);
  FloorProfile floor;
  floor.add_step(0.1, 0.002);  // 2 mm high, 10 cm ahead: the wheel crosses it
  FloorContact contact(model, floor);
  FloorContact::State x;
  x << SimulationOptions{}.initial_q, Vector5::Zero();
  contact.reset(x.head<5>());
  Vector4 currents = Vector4::Zero();
  const FloorContact::Forces forces = [&](double, const Vector5&, const Vector5& dq, Vector5& tau,
                                          double& force) {
    tau.setZero();
    tau[kWheel] = plant.actuators[0].joint_torque(currents[0], dq[kWheel]);
    for (int j = 1; j < 4; ++j)
      tau[kArm1 + j - 1] = plant.actuators[j].joint_torque(currents[j], dq[kArm1 + j - 1]);
    force = 40.0;  // a steady push, to cross the step
  };
  controller.reset(Measurement{0.0, x.head<5>(), x.tail<5>()});
  const AllocationCounter counter;
  for (int k = 0; k < 500; ++k) {
    currents = controller.update(Measurement{k * 1e-3, x.head<5>(), x.tail<5>()});
    contact.step(k * 1e-3, x, 1e-3, forces);
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(x.allFinite());
  EXPECT_GE(contact.impact_count(), 1)
      << "the wheel reached x = " << contact.path_point(x.head<5>()).position.x() << " m";
}

// simulate() sizes its log before the loop: twice the duration, the same allocations.
TEST(NoAllocation, ASimulationAllocatesTheSameForAnyDuration) {
  if (!AllocationCounter::supported()) GTEST_SKIP() << "malloc cannot be counted here";
  const auto allocations = [](double duration) {
    const PlantParams plant = PlantParams::paper();
    PaperControllerConfig config;
    config.model = plant.robot;
    PaperController controller(config);
    SpringDamperContact environment = SpringDamperContact::paper_injection();
    SimulationOptions options;
    options.duration = duration;
    const AllocationCounter counter;
    const SimulationLog log = simulate(plant, controller, environment, options);
    EXPECT_FALSE(log.fell);
    return counter.count();
  };
  const auto short_run = allocations(1.0), long_run = allocations(2.0);
  std::printf("allocations: %zu for 1 s, %zu for 2 s\n", short_run, long_run);
  EXPECT_EQ(short_run, long_run);
}

}  // namespace
}  // namespace twowheel
