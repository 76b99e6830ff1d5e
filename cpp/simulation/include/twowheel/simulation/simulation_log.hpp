#pragma once
/// \file simulation_log.hpp
/// The log of a closed-loop run: the time, the states, the inputs and the outputs (the plant's
/// measured and true signals, then the controller's named signals), each channel labelled.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "twowheel/control/controller.hpp"
#include "twowheel/core/types.hpp"
#include "twowheel/model/robot_model.hpp"

namespace twowheel {

/// What the simulator logs of the plant at one sample t_k (SimulationLog::write).
struct LogSample {
  double time = 0.0;                        ///< t_k, s
  Vector5 q = Vector5::Zero();              ///< (5,) rad, true
  Vector5 dq = Vector5::Zero();             ///< (5,) rad/s, true
  Measurement measurement;                  ///< what the controller saw
  Vector4 currents = Vector4::Zero();       ///< (4,) A, the references from t_k
  Vector4 motor_torques = Vector4::Zero();  ///< (4,) N·m, Kt·clip(I)
  double wheel_position = 0.0;              ///< R(θw + θ0), m
  double wheel_force = 0.0;                 ///< N, the environment's, +X
  Vector2 wheel_centre = Vector2::Zero();   ///< (2,) m, the axle's (x, z)
  FloorReaction floor;                      ///< the floor's reaction on the wheel
  bool wedged = false;                      ///< the wheel sits in a kink
  Vector2 cog = Vector2::Zero();            ///< (2,) m, true COG rel. axle
  Vector2 arm_cog = Vector2::Zero();        ///< (2,) m, true arm COG rel. shoulder
  double wheel_load_force = 0.0;            ///< N, see SimulationLog::wheel_load_force
};

/// A flight of the wheel in the compliant contact mode: from the last touch to the landing.
struct Hop {
  double start_time = 0.0;       ///< s, when the wheel left the floor
  double air_time = 0.0;         ///< s, in the air
  double landing_impulse = 0.0;  ///< N·s, ∫F_n dt over the landing's compression (touch-down
                                 ///< until the penetration stops growing)
};

/// Logs sampled at the controller's instants t_k = k·Ts, k = 0..n−1 (row k of every view).
/// The state is the true one (before sensor noise); the controller's view is in `measured_q`,
/// `measured_dq`.
///
/// The channels, in the order of the buffer (labels as `state_labels()`, `input_labels()`,
/// `output_labels()` give them):
///   time, s;
///   states (10): q (5) rad `theta_w theta_0 theta_1 theta_2 theta_3`, dq (5) rad/s
///     `dtheta_w … dtheta_3`;
///   inputs (4): the current references, A, held until t_{k+1}: `current_wheel`,
///     `current_arm_1` … `current_arm_3`;
///   outputs: the plant's (kPlantOutputs, listed at `plant_output_labels()`), then the
///     controller's signals under the names its `signal_names()` gave (units in its docs).
///
/// Sample-major: one buffer the log owns holds sample after sample, each sample's channels
/// contiguous in the order above, so the simulator writes one sequential stream (a layout
/// with a run per channel had 56 write streams, more than the hardware prefetches, and cost
/// a fifth of a run). Every named view below, and every group of channels, is a strided view
/// of that buffer, which Python sees without a copy as (channels, samples). One allocation
/// rather than forty is what lets the C allocator keep the memory for the next run instead of
/// returning it to the system: a fresh log's pages cost a tenth of a 10 s run in page faults.
struct SimulationLog {
  /// (n,) view of a channel, `sample_stride()` doubles between samples.
  using Vector = Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<>>;
  /// (n, k) view of k consecutive channels: row i is sample i's k values, contiguous.
  using Table = Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>,
                           0, Eigen::OuterStride<>>;
  /// Views of nothing (what an empty log's views are).
  static Vector empty() { return Vector(nullptr, 0, Eigen::InnerStride<>(1)); }
  static Table empty(Eigen::Index columns) {
    return Table(nullptr, 0, columns, Eigen::OuterStride<>(columns));
  }

  static constexpr Eigen::Index kStates = 10;        ///< q then dq
  static constexpr Eigen::Index kInputs = 4;         ///< the motor currents
  static constexpr Eigen::Index kPlantOutputs = 29;  ///< outputs before the controller's signals
  /// Channels a sample takes before the controller's signals: time, states, inputs, the
  /// plant's outputs.
  static constexpr Eigen::Index kFixedChannels = 1 + kStates + kInputs + kPlantOutputs;

  Vector time = empty();              ///< (n,) s
  Table q = empty(5), dq = empty(5);  ///< (n,5) rad, rad/s: the states
  Table currents = empty(4);          ///< (n,4) A, the inputs
  // The plant's outputs, in the order of plant_output_labels().
  Table measured_q = empty(5), measured_dq = empty(5);  ///< (n,5)
  Table motor_torques = empty(4);                       ///< (n,4) N·m, Kt·clip(I)
  Vector wheel_position = empty();  ///< (n,) m, the travel R(θw + θ0) (arc length on a profile)
  Vector wheel_force = empty();     ///< (n,) N, true force on the wheel (+X), at t_k
  Table wheel_centre = empty(2);    ///< (n,2) m, the axle's (x, z)
  Table floor_force = empty(2);     ///< (n,2) N, the floor's reaction on the wheel
  Vector floor_normal_force = empty(), floor_tangential_force = empty();  ///< (n,) N
  Vector floor_axle_torque = empty();  ///< (n,) N·m, the floor's torque about the axle
  Vector wedged = empty();             ///< (n,) 1 where the wheel sits in a kink, else 0
  Table cog = empty(2);                ///< (n,2) m, true COG rel. axle, (x, z)
  Table arm_cog = empty(2);            ///< (n,2) m, true arm COG rel. shoulder, (x, z)
  /// (n,) N: the true load the wheel's reaction torque observer estimates, as a horizontal
  /// force on the axle: (row θw of the level rolling model's M q̈ + H + G at the true q, q̇,
  /// q̈, minus the wheel's joint torque) / R. On the level floor with rigid rolling it is the
  /// environment's force; on a profile or with the compliant contact it adds what the floor
  /// does beyond level rolling (a step's push back, a slope, slip).
  Vector wheel_load_force = empty();
  /// (n, k) the controller's signals, column j named signal_names[j] (NaN where the
  /// controller wrote none).
  Table controller_signals = empty(0);

  bool fell = false;
  double fall_time = std::numeric_limits<double>::quiet_NaN();  ///< s, NaN if it did not fall
  /// Rigid rolling: the floor's normal force went negative (the wheel would leave the floor;
  /// that model has no flight phase). Compliant contact: the wheel was in the air longer than
  /// ContactParams::air_time_limit. The run ends at that sample.
  bool left_floor = false;
  double left_floor_time = std::numeric_limits<double>::quiet_NaN();  ///< s
  /// Compliant mode: the wheel's flights that ended in a landing, in order.
  std::vector<Hop> hops;
  int impact_count = 0;                        ///< impacts at kinks (plastic; every strike counts)
  double impact_energy_loss = 0.0;             ///< J, kinetic energy the impacts removed
  double sample_time = 0.0, plant_step = 0.0;  ///< s

  SimulationLog() = default;
  /// Room for `samples` samples, every channel of that length (values unset), with one output
  /// channel per name in `signal_names` after the plant's. Throws std::invalid_argument if a
  /// name is empty, repeated or one of the log's own labels, naming its index and the name.
  explicit SimulationLog(Eigen::Index samples, std::vector<std::string> signal_names = {});
  SimulationLog(const SimulationLog& other);      ///< a deep copy
  SimulationLog(SimulationLog&& other) noexcept;  ///< leaves `other` empty (0 samples)
  SimulationLog& operator=(SimulationLog other) noexcept;
  ~SimulationLog() = default;

  /// Samples logged (every view's length).
  Eigen::Index samples() const { return time.size(); }
  /// Keeps the first `samples` samples (a run that ended early).
  void truncate(Eigen::Index samples);

  /// Writes the plant's channels of sample `k` (0 ≤ k < samples(), unchecked: the hot path).
  void write(Eigen::Index k, const LogSample& sample);
  /// Writes `controller`'s signals at sample `k` (its write_signals() into the sample's
  /// signal channels, filled with NaN first); nothing if it logs none.
  void write_signals(Eigen::Index k, const Controller& controller);

  /// Doubles between one sample's values and the next's: the number of channels.
  Eigen::Index sample_stride() const { return channel_count(); }
  /// (n, 10) the states, q then dq; (n, 4) the inputs; (n, kPlantOutputs + k) the outputs.
  Table states() const { return channels(1, kStates); }
  Table inputs() const { return channels(1 + kStates, kInputs); }
  Table outputs() const { return channels(1 + kStates + kInputs, kPlantOutputs + signal_count()); }

  /// The controller's signal names, in the order of `controller_signals`' columns.
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  Eigen::Index signal_count() const { return static_cast<Eigen::Index>(signal_names_.size()); }
  /// (n,) the controller's signal `name`; throws std::invalid_argument naming it and the
  /// names there are.
  Vector signal(const std::string& name) const;

  /// The labels of states(), inputs() and the plant's part of outputs(), in channel order.
  static const std::vector<std::string>& state_labels();
  static const std::vector<std::string>& input_labels();
  static const std::vector<std::string>& plant_output_labels();
  /// plant_output_labels() then signal_names(): one per column of outputs().
  std::vector<std::string> output_labels() const;

 private:
  Table channels(Eigen::Index first, Eigen::Index count) const;
  // Points every view at its place in storage_, `rows` samples long.
  void seat(Eigen::Index rows);
  void copy_scalars(const SimulationLog& other);  // the outcome and the steps, not the values
  Eigen::Index channel_count() const { return kFixedChannels + signal_count(); }
  std::unique_ptr<double[]> storage_;
  Eigen::Index capacity_ = 0;
  std::vector<std::string> signal_names_;
};

}  // namespace twowheel
