// The dynamics and the fixed-size integrator step allocate no heap memory.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "allocation_counter.hpp"
#include "twowheel/integrators.hpp"
#include "twowheel/robot_model.hpp"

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

}  // namespace
}  // namespace twowheel
