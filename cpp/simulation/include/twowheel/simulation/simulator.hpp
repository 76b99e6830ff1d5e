#pragma once
/// \file simulator.hpp
/// The closed loop: a sampled controller (zero-order hold) on the continuous plant, integrated
/// by RK4 at a finer step, with the environment acting on the wheel.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "twowheel/model/actuator.hpp"
#include "twowheel/control/controller.hpp"
#include "twowheel/simulation/environment.hpp"
#include "twowheel/terrain/floor_profile.hpp"
#include "twowheel/model/robot_model.hpp"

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

  /// Every field once, in declaration order, as `visit("name", &PlantParams::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("robot", &PlantParams::robot);
    visit("actuators", &PlantParams::actuators);
  }
};

/// Gaussian sensor noise, per coordinate, with its own seeded generator.
struct SensorNoise {
  Vector5 angle_std = Vector5::Zero();  ///< rad
  Vector5 rate_std = Vector5::Zero();   ///< rad/s
  std::uint64_t seed = 0;
  void validate() const;

  /// Every field once, in declaration order, as `visit("name", &SensorNoise::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("angle_std", &SensorNoise::angle_std);
    visit("rate_std", &SensorNoise::rate_std);
    visit("seed", &SensorNoise::seed);
  }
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

  /// Every field once, in declaration order, as `visit("name", &SensorFault::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("coordinate", &SensorFault::coordinate);
    visit("start_time", &SensorFault::start_time);
    visit("end_time", &SensorFault::end_time);
    visit("mode", &SensorFault::mode);
  }
};

/// "freeze" or "nan".
const char* to_string(SensorFault::Mode mode);

struct SimulationOptions {
  double duration = 10.0;   ///< s
  double plant_step = 1e-3;  ///< the largest RK4 step, s: each controller interval Ts is
                            ///< split into ⌈Ts / plant_step⌉ equal steps (the log's
                            ///< plant_step is the step taken). 1e-3 s (at Ts = 1 ms one step
                            ///< per sample, the currents held over it): halving it changes the paper
                            ///< scenario's q by 1.8e-5 rad, θ0 by 2.7e-6 rad, the contact
                            ///< force by 3.7 mN; halving again by 1.9e-6 rad
                            ///< (tests/cpp/closed_loop_test)
  double fall_angle = 0.8;  ///< |θ0| beyond this (rad) is a fall and ends the run
  Vector5 initial_q = (Vector5() << 0.0, 0.05, 0.8, -1.4, 0.6).finished();  ///< rad
  Vector5 initial_dq = Vector5::Zero();  ///< rad/s
  SensorNoise noise;
  std::vector<SensorFault> sensor_faults;  ///< applied after the noise, in order
  /// RK4 steps per controller interval of `sample_time` (s): ⌈sample_time / plant_step⌉.
  double steps_per_sample(double sample_time) const;
  /// The most steps an interval may take (a plant_step far below Ts is a mistake, not a plan).
  static constexpr double kMaxStepsPerSample = 1e6;
  void validate(double sample_time) const;

  /// Every field once, in declaration order, as `visit("name", &SimulationOptions::name)`:
  /// the one field list the bindings and the scenario files are built from
  /// (docs/architecture.md, "One field list").
  template <class Visitor>
  static void visit_fields(Visitor&& visit) {
    visit("duration", &SimulationOptions::duration);
    visit("plant_step", &SimulationOptions::plant_step);
    visit("fall_angle", &SimulationOptions::fall_angle);
    visit("initial_q", &SimulationOptions::initial_q);
    visit("initial_dq", &SimulationOptions::initial_dq);
    visit("noise", &SimulationOptions::noise);
    visit("sensor_faults", &SimulationOptions::sensor_faults);
  }
};

/// Logs sampled at the controller's instants t_k = k·Ts, k = 0..n−1 (row k). The state is the
/// true one (before sensor noise); the controller's view is in `measured_q`, `measured_dq`.
///
/// Every column is a view into one buffer the log owns (60 doubles a sample). One allocation
/// rather than forty is what lets the C allocator keep the memory for the next run instead of
/// returning it to the system: a fresh log's pages cost a tenth of a 10 s run in page faults.
struct SimulationLog {
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Vector = Eigen::Map<Eigen::VectorXd>;  ///< (n,) view of a column
  using Table = Eigen::Map<Matrix>;            ///< (n, k) row-major view of k columns

  Vector time{nullptr, 0};
  Table q{nullptr, 0, 5}, dq{nullptr, 0, 5};                    ///< (n,5) rad, rad/s
  Table measured_q{nullptr, 0, 5}, measured_dq{nullptr, 0, 5};  ///< (n,5)
  Table currents{nullptr, 0, 4};       ///< (n,4) A, the references (held until t_{k+1})
  Table motor_torques{nullptr, 0, 4};  ///< (n,4) N·m, Kt·clip(I)
  Vector wheel_force{nullptr, 0};      ///< (n,) N, true force on the wheel (+X), at t_k
  Table wheel_centre{nullptr, 0, 2};   ///< (n,2) m, the axle's (x, z)
  Table floor_force{nullptr, 0, 2};    ///< (n,2) N, the floor's reaction on the wheel
  Vector floor_normal_force{nullptr, 0}, floor_tangential_force{nullptr, 0};  ///< (n,) N
  Vector floor_axle_torque{nullptr, 0};  ///< (n,) N·m, the floor's torque about the axle
  Vector wedged{nullptr, 0};             ///< (n,) 1 where the wheel sits in a kink, else 0
  Table cog{nullptr, 0, 2};              ///< (n,2) m, true COG rel. axle
  Table arm_cog{nullptr, 0, 2};          ///< (n,2) m, true arm COG rel. shoulder
  // Controller signals (NaN for controllers that report none).
  Vector reference_position{nullptr, 0}, reference_velocity{nullptr, 0},
      body_angle_command{nullptr, 0}, wheel_acceleration_command{nullptr, 0},
      wheel_position_command{nullptr, 0}, wheel_velocity_command{nullptr, 0},
      wheel_acceleration_reference{nullptr, 0}, reaction_torque_estimate{nullptr, 0},
      environment_force_estimate{nullptr, 0}, compliance_position{nullptr, 0},
      pendulum_length{nullptr, 0}, pendulum_angle{nullptr, 0};
  Table disturbance_estimates{nullptr, 0, 4};  ///< (n,4) N·m
  Table cog_command{nullptr, 0, 2};            ///< (n,2) m
  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();  ///< s, NaN if it did not fall
  /// The floor's normal force went negative: the wheel would leave the floor, and the run ends
  /// at that sample (the model has no flight phase).
  bool left_floor = false;
  double left_floor_time = std::numeric_limits<double>::quiet_NaN();  ///< s
  int impact_count = 0;             ///< impacts at kinks (plastic; every strike counts)
  double impact_energy_loss = 0.0;  ///< J, kinetic energy the impacts removed
  double sample_time = 0.0, plant_step = 0.0;

  /// Doubles a sample takes in the buffer.
  static constexpr Eigen::Index kValuesPerSample = 60;

  SimulationLog() = default;
  /// Room for `samples` samples, every column of that length (values unset).
  explicit SimulationLog(Eigen::Index samples);
  SimulationLog(const SimulationLog& other);  ///< a deep copy
  SimulationLog(SimulationLog&& other) noexcept;  ///< leaves `other` empty (0 samples)
  SimulationLog& operator=(SimulationLog other) noexcept;
  ~SimulationLog() = default;

  /// Samples logged (the columns' length).
  Eigen::Index samples() const { return time.size(); }
  /// Keeps the first `samples` samples (a run that ended early).
  void truncate(Eigen::Index samples);

 private:
  // Points every column at its place in storage_ (`capacity_` rows a column), `rows` long.
  void seat(Eigen::Index rows);
  void copy_scalars(const SimulationLog& other);  // the outcome and the steps, not the columns
  std::unique_ptr<double[]> storage_;
  Eigen::Index capacity_ = 0;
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
