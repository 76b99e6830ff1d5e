#pragma once
/// \file simulator.hpp
/// The closed loop: a sampled controller (zero-order hold) on the continuous plant, integrated
/// by RK4 at a finer step, with the environment acting on the wheel.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "twowheel/actuator.hpp"
#include "twowheel/controller.hpp"
#include "twowheel/environment.hpp"
#include "twowheel/floor_profile.hpp"
#include "twowheel/robot_model.hpp"

namespace twowheel {

/// The plant: rigid-body dynamics plus one actuator per motor (wheel, arm 1..3).
struct PlantParams {
  RobotParams robot;
  std::array<ActuatorParams, 4> actuators;
  /// The defaults of the paper scenario (docs/controller.md): Table 6 with reflected rotor
  /// inertias (0.5, 0.05, 0.05, 0.05) kg·m²; wheel Kt = 2 N·m/A, 30 A; arm Kt = 1 N·m/A,
  /// 20 A; wheel friction 0.96 N·m + 13.6 N·m·s/rad (eq. (54)); arm friction 0.1 + 0.1.
  static PlantParams paper();
  void validate() const;
};

/// Gaussian sensor noise, per coordinate, with its own seeded generator.
struct SensorNoise {
  Vector5 angle_std = Vector5::Zero();  ///< rad
  Vector5 rate_std = Vector5::Zero();   ///< rad/s
  std::uint64_t seed = 0;
  void validate() const;
};

/// A sensor fault on one coordinate (its angle and its rate) during [start_time, end_time):
/// `freeze` holds the last measurement before the fault (the sensor's first reading if the
/// fault starts at t = 0); `nan` feeds NaN to the controller. The noise sequence of the other
/// coordinates is the same with and without faults.
struct SensorFault {
  enum class Mode { freeze, nan };
  int coordinate = 1;  ///< index into q: 0 θw, 1 θ0 (the inclination sensor), 2..4 the arm
  double start_time = 0.0;                                     ///< s
  double end_time = std::numeric_limits<double>::infinity();  ///< s
  Mode mode = Mode::freeze;
  bool active(double t) const { return t >= start_time && t < end_time; }
  /// Throws std::invalid_argument naming `name`.field, the expected form and the value.
  void validate(const std::string& name) const;
};

/// "freeze" or "nan".
const char* to_string(SensorFault::Mode mode);

struct SimulationOptions {
  double duration = 10.0;   ///< s
  double plant_step = 1e-3;  ///< RK4 step, s; the controller's sample time must be a whole
                            ///< multiple of it. 1e-3 s (= Ts: one step per sample, the
                            ///< currents held over it): halving it changes the paper
                            ///< scenario's q by 1.8e-5 rad, θ0 by 2.7e-6 rad, the contact
                            ///< force by 3.7 mN; halving again by 1.9e-6 rad
                            ///< (tests/cpp/closed_loop_test)
  double fall_angle = 0.8;  ///< |θ0| beyond this (rad) is a fall and ends the run
  Vector5 initial_q = (Vector5() << 0.0, 0.05, 0.8, -1.4, 0.6).finished();  ///< rad
  Vector5 initial_dq = Vector5::Zero();  ///< rad/s
  SensorNoise noise;
  std::vector<SensorFault> sensor_faults;  ///< applied after the noise, in order
  void validate(double sample_time) const;
};

/// Logs sampled at the controller's instants t_k = k·Ts, k = 0..n−1 (row k). The state is the
/// true one (before sensor noise); the controller's view is in `measured_q`, `measured_dq`.
struct SimulationLog {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  Eigen::VectorXd time;
  Matrix q, dq, measured_q, measured_dq;  ///< (n,5)
  Matrix currents;                         ///< (n,4) A, the references (held until t_{k+1})
  Matrix motor_torques;                    ///< (n,4) N·m, Kt·clip(I)
  Eigen::VectorXd wheel_force;             ///< (n,) N, true force on the wheel (+X), at t_k
  Matrix wheel_centre;                     ///< (n,2) m, the axle's (x, z)
  Matrix floor_force;                      ///< (n,2) N, the floor's reaction on the wheel
  Eigen::VectorXd floor_normal_force, floor_tangential_force;  ///< (n,) N
  Eigen::VectorXd floor_axle_torque;       ///< (n,) N·m, the floor's torque about the axle
  Eigen::VectorXd wedged;                  ///< (n,) 1 where the wheel sits in a kink, else 0
  Matrix cog;                              ///< (n,2) m, true COG rel. axle
  Matrix arm_cog;                          ///< (n,2) m, true arm COG rel. shoulder
  // Controller signals (NaN for controllers that report none).
  Eigen::VectorXd reference_position, reference_velocity, body_angle_command,
      wheel_acceleration_command, wheel_position_command, wheel_velocity_command,
      wheel_acceleration_reference, reaction_torque_estimate, environment_force_estimate,
      compliance_position, pendulum_length, pendulum_angle;
  Matrix disturbance_estimates;  ///< (n,4) N·m
  Matrix cog_command;            ///< (n,2) m
  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();  ///< s, NaN if it did not fall
  /// The floor's normal force went negative: the wheel would leave the floor, and the run ends
  /// at that sample (the model has no flight phase).
  bool left_floor = false;
  double left_floor_time = std::numeric_limits<double>::quiet_NaN();  ///< s
  int impact_count = 0;             ///< impacts at kinks (plastic; every strike counts)
  double impact_energy_loss = 0.0;  ///< J, kinetic energy the impacts removed
  double sample_time = 0.0, plant_step = 0.0;
};

/// Runs `controller` against the plant in `environment`, the wheel rolling on `floor`.
/// Deterministic: the same inputs give bitwise the same log. Throws std::invalid_argument for
/// bad options and SimulationError if a current or the state becomes non-finite, or if the
/// controller rejects a non-finite measurement (a `nan` sensor fault), naming the step, the
/// time and the signal (and the fault). A fall and a wheel leaving the floor are outcomes: the log
/// ends at the first sample with |θ0| > fall_angle or a negative normal force.
/// `progress`, if set, is called with (samples done, samples in all) every kProgressInterval
/// samples and once at the end; it may throw to stop the run.
using ProgressCallback = std::function<void(long done, long total)>;
inline constexpr long kProgressInterval = 1000;
SimulationLog simulate(const PlantParams& plant, Controller& controller, Environment& environment,
                       const SimulationOptions& options, const FloorProfile& floor = FloorProfile(),
                       const ProgressCallback& progress = nullptr);

}  // namespace twowheel
