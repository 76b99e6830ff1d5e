// The compliant plant's stepping: the RK4 substeps its contact needs, and the closed loop's
// accuracy at the default plant step against runs at finer steps.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "twowheel/control/paper_controller.hpp"
#include "twowheel/simulation/compliant_plant.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel {
namespace {

SimulationLog compliant_paper_run(double plant_step, double duration,
                                  double slip_velocity = ContactParams{}.slip_velocity) {
  const PlantParams plant = PlantParams::paper();
  PaperControllerConfig config;
  config.model = plant.robot;
  PaperController controller(config);
  SimulationOptions options;
  options.duration = duration;
  options.plant_step = plant_step;
  options.contact.compliant = true;
  options.contact.slip_velocity = slip_velocity;
  ReferenceSpringDamperContact contact = ReferenceSpringDamperContact::paper_injection();
  return simulate(plant, controller, contact, options);
}

// The paper scenario with the compliant contact at its defaults (10 s, the (53) contact from
// 4.5 s) at the default plant step, which the friction rule takes in two RK4 steps of 0.5 ms
// (λh = 2.36 at 1 ms under twice the weight, more than the rule's 2), against the same run at
// RK4 steps of 0.25, 0.125 and 0.0625 ms. Measured: the body angle within 6.3e-6 rad of the
// finest run (a seventh of a 17-bit encoder count; 9.3e-6 rad with the enveloping tyre); one RK4
// step of 1 ms (λh = 2.36, inside RK4's stability interval, which ends at 2.785) was 28 times
// further off (1.8e-4 rad), so the rule stays: the stiff regularized friction sets the step, not
// stability alone.
TEST(CompliantSimulation, TheDefaultStepIsWithinAQuarterEncoderCountOfConverged) {
  const double h = SimulationOptions{}.plant_step;
  std::vector<SimulationLog> logs;
  for (double step : {h, h / 4, h / 8, h / 16}) {
    logs.push_back(compliant_paper_run(step, 10.0));
    ASSERT_FALSE(logs.back().fell);
    ASSERT_EQ(logs.back().time.size(), logs.front().time.size());
  }
  EXPECT_EQ(logs.front().plant_step, h / 2);  // two substeps
  std::vector<double> change;
  for (std::size_t i = 0; i + 1 < logs.size(); ++i) {
    const SimulationLog &a = logs[i], &b = logs[i + 1];
    change.push_back((a.q.col(kBody) - b.q.col(kBody)).cwiseAbs().maxCoeff());
    std::printf("RK4 step %.4g s → %.4g s: max |Δq| %.3g rad, |Δθ0| %.3g rad, |Δx| %.3g m\n",
                a.plant_step, b.plant_step, (a.q - b.q).cwiseAbs().maxCoeff(), change.back(),
                (a.wheel_centre.col(0) - b.wheel_centre.col(0)).cwiseAbs().maxCoeff());
  }
  // Halving the step shrinks the change: fourth order at first (measured ×64 from the first
  // change to the second), less at the finest steps, where the tyre's force, only C¹ where a
  // stretch of contact begins, and the controller's zero-order hold take over (measured ×2.09,
  // at 7e-8 rad). So the changes must at least halve, and the default's distance to the
  // converged run is bounded by their sum plus the geometric tail at the last ratio.
  const double last_ratio = change[1] / change[2];
  EXPECT_GT(change[0] / change[1], 4.0);
  EXPECT_GT(last_ratio, 2.0);
  const double encoder_count = 2 * 3.14159265358979323846 / (1 << 17);
  const double default_error =
      change[0] + change[1] + change[2] + change[2] / (last_ratio - 1.0);  // to the converged run
  std::printf("default step's |Δθ0| to the converged run <= %.3g rad (encoder count %.3g)\n",
              default_error, encoder_count);
  EXPECT_LT(default_error, encoder_count / 4.0);
}

// The friction rule's λh bound does not make one 1 ms step accurate: with a regularization 1.2
// times the default's (v_s = 0.06 m/s, λh = 1.97 at 1 ms under twice the weight, so the rule
// takes one RK4 step of 1 ms), one step is far outside the quarter encoder count, while one
// step of 0.5 ms is inside it (measured 1.76e-3 rad at 1 ms, 2.1e-6 rad at 0.5 ms, each against
// the run at 62.5 µs). A softer friction makes the 1 ms step worse, not better
// (docs/performance.md, "Why the second substep stays").
TEST(CompliantSimulation, OneStepOfOneMillisecondIsOutsideTheBoundEvenWithASofterFriction) {
  const double h = SimulationOptions{}.plant_step, slip_velocity = 0.06;
  const SimulationLog one = compliant_paper_run(h, 10.0, slip_velocity);
  const SimulationLog half = compliant_paper_run(h / 2, 10.0, slip_velocity);
  const SimulationLog fine = compliant_paper_run(h / 16, 10.0, slip_velocity);
  ASSERT_FALSE(one.fell || half.fell || fine.fell);
  ASSERT_EQ(one.time.size(), fine.time.size());
  ASSERT_EQ(half.time.size(), fine.time.size());
  EXPECT_EQ(one.plant_step, h);  // one substep: the friction's rule is met
  EXPECT_EQ(half.plant_step, h / 2);
  const double one_error = (one.q.col(kBody) - fine.q.col(kBody)).cwiseAbs().maxCoeff();
  const double half_error = (half.q.col(kBody) - fine.q.col(kBody)).cwiseAbs().maxCoeff();
  const double encoder_count = 2 * 3.14159265358979323846 / (1 << 17);
  std::printf("v_s = %.3g m/s: |Δθ0| to the 62.5 µs run %.3g rad at 1 ms, %.3g rad at 0.5 ms\n",
              slip_velocity, one_error, half_error);
  EXPECT_GT(one_error, encoder_count / 4.0);
  EXPECT_LT(half_error, encoder_count / 4.0);
}

}  // namespace
}  // namespace twowheel
