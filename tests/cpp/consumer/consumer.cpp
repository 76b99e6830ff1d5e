// A user's program against the installed twowheel package: the model layer (one state's
// forward dynamics, checked against the inverse dynamics) and the simulation layer (the
// paper's controller balancing from a tilt). Exit status 0 only if both hold, so a package
// whose headers, libraries or Eigen do not fit together fails the ctest test that runs it.

#include <cmath>
#include <cstdio>

#include <twowheel/control/paper_controller.hpp>
#include <twowheel/model/robot_model.hpp>
#include <twowheel/simulation/simulator.hpp>

int main() {
  using namespace twowheel;
  std::printf("twowheel package %s\n", EXPECTED_VERSION);

  // q̈ = forward_dynamics(q, q̇, τ) must give back τ through inverse_dynamics (N·m).
  const RobotModel model;  // RobotParams{} = Table 6
  Vector5 q, dq, tau;
  q << 0.0, 0.05, 0.3, -0.2, 0.1;   // rad
  dq << 0.1, -0.2, 0.3, 0.0, 0.2;   // rad/s
  tau << 1.0, 0.0, 0.5, -0.5, 0.2;  // N·m
  const Vector5 ddq = model.forward_dynamics(q, dq, tau);
  const double residual = (model.inverse_dynamics(q, dq, ddq) - tau).cwiseAbs().maxCoeff();
  std::printf("forward/inverse dynamics residual: %.3g N·m\n", residual);
  if (!ddq.allFinite() || residual > 1e-9) return 1;

  // The paper's controller balances the paper's plant from θ0(0) = 0.05 rad within 2 s.
  const PlantParams plant = PlantParams::paper();
  PaperControllerConfig config;
  config.model = plant.robot;
  config.motion.start_time = INFINITY;  // balance in place
  PaperController controller(config);
  SimulationOptions options;
  options.duration = 2.0;  // s
  const SimulationLog log = simulate(plant, controller, FreeFloor(), options);
  const double final_body_angle = std::abs(log.q(log.samples() - 1, kBody));
  std::printf("2 s balance: fell %d, final |θ0| %.3g rad\n", log.fell ? 1 : 0, final_body_angle);
  if (log.fell || log.samples() < 2 || !(final_body_angle < 0.02)) return 1;
  return 0;
}
