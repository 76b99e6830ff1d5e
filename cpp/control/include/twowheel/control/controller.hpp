#pragma once
/// \file controller.hpp
/// The controller interface the simulator runs: what a controller sees, what it returns and
/// the signals it declares and logs.

#include <memory>
#include <string>
#include <vector>

#include "twowheel/core/types.hpp"

namespace twowheel {

/// Motor currents, A: (wheel, arm 1, arm 2, arm 3).
using Vector4 = Eigen::Matrix<double, 4, 1>;

/// What a controller sees at a sample: the sensors of the real robot (encoders for θw and the
/// arm joints, the inclination sensor and gyro for θ0), never the plant's true state or force.
struct Measurement {
  double time = 0.0;             ///< s
  Vector5 q = Vector5::Zero();   ///< (5,) rad
  Vector5 dq = Vector5::Zero();  ///< (5,) rad/s
};

/// Where a controller writes its signals at one sample: (signal_names().size(),), one value
/// per name in that order, each in the unit the controller's docs give.
using SignalValues = Eigen::Ref<Eigen::VectorXd>;

/// A sampled controller: reset once with the first measurement, then update once per sample.
///
/// Parameters and run state: simulate() runs its own clone() (made at the start, reset with the
/// first measurement), as it runs its own clone of the environment, so the caller's controller
/// is never written and one controller can serve many runs, serial or concurrent.
///
/// Named signals: a controller that logs internal signals declares them in signal_names()
/// and writes their values in write_signals(); the simulator logs them as labelled output
/// channels (SimulationLog::controller_signals).
class Controller {
 public:
  virtual ~Controller() = default;
  /// A copy with everything it holds, run state included (a copy constructor suffices for a
  /// controller whose members are values: `return std::make_unique<Mine>(*this);`).
  virtual std::unique_ptr<Controller> clone() const = 0;
  /// Sample time Ts, s: the simulator holds each output for this long.
  virtual double sample_time() const = 0;
  virtual void reset(const Measurement& measurement) = 0;
  /// Current references (A) to hold until the next sample.
  virtual Vector4 update(const Measurement& measurement) = 0;
  /// The names of the signals it logs (none by default), read once per run before reset():
  /// the labels of the log's columns, so each is non-empty, unique and none of the log's own
  /// labels (SimulationLog's constructor checks).
  virtual std::vector<std::string> signal_names() const { return {}; }
  /// Writes the signals of the last update() into `values`, (signal_names().size(),). Called
  /// after every update() when there are signals; `values` arrives filled with NaN, so a
  /// value left unwritten (not applicable at this sample) logs as NaN. It runs every sample:
  /// it must not allocate.
  virtual void write_signals(SignalValues values) const { static_cast<void>(values); }
};

}  // namespace twowheel
