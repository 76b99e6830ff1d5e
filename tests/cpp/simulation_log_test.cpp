// The log's channels and labels, and the controllers' named signals in it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "twowheel/control/paper_controller.hpp"
#include "twowheel/simulation/simulation_log.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel {
namespace {

// Zero currents, and two signals: the sample's time doubled (s), and one it never writes.
class TwoSignalController : public Controller {
 public:
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<TwoSignalController>(*this);
  }
  double sample_time() const override { return 1e-3; }
  void reset(const Measurement&) override {}
  Vector4 update(const Measurement& m) override {
    last_time_ = m.time;
    return Vector4::Zero();
  }
  std::vector<std::string> signal_names() const override { return {"twice_time", "unwritten"}; }
  void write_signals(SignalValues values) const override { values[0] = 2.0 * last_time_; }

 private:
  double last_time_ = 0.0;
};

class NamedController : public TwoSignalController {
 public:
  explicit NamedController(std::vector<std::string> names) : names_(std::move(names)) {}
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<NamedController>(*this);
  }
  std::vector<std::string> signal_names() const override { return names_; }

 private:
  std::vector<std::string> names_;
};

SimulationLog run(Controller& controller, double duration = 0.05) {
  FreeFloor environment;
  SimulationOptions options;
  options.duration = duration;
  return simulate(PlantParams::paper(), controller, environment, options);
}

std::string message_of(const std::vector<std::string>& names) {
  try {
    SimulationLog log(3, names);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "";
}

TEST(SimulationLog, LabelsEveryChannelOnceWithTheControllersSignalsLast) {
  const SimulationLog log(4, {"a", "b"});
  EXPECT_EQ(SimulationLog::state_labels().size(), 10u);
  EXPECT_EQ(SimulationLog::state_labels().front(), "theta_w");
  EXPECT_EQ(SimulationLog::state_labels()[5], "dtheta_w");
  EXPECT_EQ(SimulationLog::input_labels().size(), 4u);
  const std::vector<std::string> outputs = log.output_labels();
  ASSERT_EQ(static_cast<Eigen::Index>(outputs.size()), SimulationLog::kPlantOutputs + 2);
  EXPECT_EQ(outputs[outputs.size() - 2], "a");
  EXPECT_EQ(outputs.back(), "b");
  std::set<std::string> all(outputs.begin(), outputs.end());
  all.insert(SimulationLog::state_labels().begin(), SimulationLog::state_labels().end());
  all.insert(SimulationLog::input_labels().begin(), SimulationLog::input_labels().end());
  EXPECT_EQ(all.size(), outputs.size() + 14u) << "a label repeats";
  EXPECT_EQ(log.outputs().cols(), static_cast<Eigen::Index>(outputs.size()));
  EXPECT_EQ(log.outputs().rows(), 4);
}

// The groups python-control's shape needs are the named views, not copies of them.
TEST(SimulationLog, StatesInputsAndOutputsAreTheNamedChannels) {
  const SimulationLog log(6, {"s"});
  EXPECT_EQ(log.states().col(0).data(), log.q.col(0).data());
  EXPECT_EQ(log.states().col(5).data(), log.dq.col(0).data());
  EXPECT_EQ(log.inputs().col(0).data(), log.currents.col(0).data());
  const std::vector<std::string> labels = log.output_labels();
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (labels[i] == name) return log.outputs().col(static_cast<Eigen::Index>(i)).data();
    }
    ADD_FAILURE() << name << " is not an output label";
    return static_cast<double*>(nullptr);
  };
  EXPECT_EQ(column("measured_theta_w"), log.measured_q.col(0).data());
  EXPECT_EQ(column("measured_dtheta_3"), log.measured_dq.col(4).data());
  EXPECT_EQ(column("motor_torque_arm_3"), log.motor_torques.col(3).data());
  EXPECT_EQ(column("wheel_position"), log.wheel_position.data());
  EXPECT_EQ(column("wheel_force"), log.wheel_force.data());
  EXPECT_EQ(column("wheel_centre_z"), log.wheel_centre.col(1).data());
  EXPECT_EQ(column("floor_force_x"), log.floor_force.col(0).data());
  EXPECT_EQ(column("floor_normal_force"), log.floor_normal_force.data());
  EXPECT_EQ(column("floor_tangential_force"), log.floor_tangential_force.data());
  EXPECT_EQ(column("floor_axle_torque"), log.floor_axle_torque.data());
  EXPECT_EQ(column("wedged"), log.wedged.data());
  EXPECT_EQ(column("cog_z"), log.cog.col(1).data());
  EXPECT_EQ(column("arm_cog_x"), log.arm_cog.col(0).data());
  EXPECT_EQ(column("s"), log.signal("s").data());
  EXPECT_EQ(log.sample_stride(), SimulationLog::kFixedChannels + 1);
}

// SimulationLog::write fills a sample's row through one cursor over the buffer, not through the
// views: each view must read back the very field of LogSample it names, at that row only.
TEST(SimulationLog, AWrittenSampleReadsBackThroughEveryView) {
  SimulationLog log(3, {"s"});
  log.controller_signals.setConstant(-7.0);
  LogSample sample;
  double next = 1.0;  // every channel its own value
  const auto fill = [&next](auto& values) {
    for (Eigen::Index i = 0; i < values.size(); ++i) values[i] = next++;
  };
  sample.time = next++;
  fill(sample.q);
  fill(sample.dq);
  fill(sample.measurement.q);
  fill(sample.measurement.dq);
  fill(sample.currents);
  fill(sample.motor_torques);
  sample.wheel_position = next++;
  sample.wheel_force = next++;
  fill(sample.wheel_centre);
  fill(sample.floor.force);
  sample.floor.normal = next++;
  sample.floor.tangential = next++;
  sample.floor.axle_torque = next++;
  sample.wedged = true;
  fill(sample.cog);
  fill(sample.arm_cog);
  sample.wheel_load_force = next++;
  log.time.setZero();  // rows 0 and 2 must stay so
  log.states().setZero();
  log.inputs().setZero();
  log.outputs().leftCols(SimulationLog::kPlantOutputs).setZero();
  log.write(1, sample);
  EXPECT_EQ(log.time[1], sample.time);
  EXPECT_EQ(log.q.row(1).transpose(), sample.q);
  EXPECT_EQ(log.dq.row(1).transpose(), sample.dq);
  EXPECT_EQ(log.currents.row(1).transpose(), sample.currents);
  EXPECT_EQ(log.measured_q.row(1).transpose(), sample.measurement.q);
  EXPECT_EQ(log.measured_dq.row(1).transpose(), sample.measurement.dq);
  EXPECT_EQ(log.motor_torques.row(1).transpose(), sample.motor_torques);
  EXPECT_EQ(log.wheel_position[1], sample.wheel_position);
  EXPECT_EQ(log.wheel_force[1], sample.wheel_force);
  EXPECT_EQ(log.wheel_centre.row(1).transpose(), sample.wheel_centre);
  EXPECT_EQ(log.floor_force.row(1).transpose(), sample.floor.force);
  EXPECT_EQ(log.floor_normal_force[1], sample.floor.normal);
  EXPECT_EQ(log.floor_tangential_force[1], sample.floor.tangential);
  EXPECT_EQ(log.floor_axle_torque[1], sample.floor.axle_torque);
  EXPECT_EQ(log.wedged[1], 1.0);
  EXPECT_EQ(log.cog.row(1).transpose(), sample.cog);
  EXPECT_EQ(log.arm_cog.row(1).transpose(), sample.arm_cog);
  EXPECT_EQ(log.wheel_load_force[1], sample.wheel_load_force);
  EXPECT_EQ(log.signal("s")[1], -7.0) << "the controller's signals are not the sample's";
  for (const Eigen::Index k : {0, 2}) {
    EXPECT_EQ(log.time[k] + log.states().row(k).norm() + log.inputs().row(k).norm() +
                  log.outputs().row(k).head(SimulationLog::kPlantOutputs).norm(),
              0.0)
        << "row " << k << " was written";
  }
}

TEST(SimulationLog, RefusesSignalNamesThatWouldMakeALabelAmbiguous) {
  EXPECT_EQ(message_of({"a", ""}), "signal_names()[1] must not be empty");
  EXPECT_EQ(message_of({"a", "b", "a"}), "signal_names()[2] = 'a' repeats signal_names()[0]");
  for (const std::string reserved : {"time", "theta_0", "current_wheel", "wheel_force"}) {
    EXPECT_NE(message_of({reserved})
                  .find("signal_names()[0] = '" + reserved + "' is a label of the log's own"),
              std::string::npos)
        << reserved;
  }
  EXPECT_EQ(message_of({"fine", "also_fine"}), "");
  NamedController repeated({"x", "x"});
  EXPECT_THROW(run(repeated), std::invalid_argument);
}

TEST(SimulationLog, LogsWhatTheControllerWritesAndNaNWhereItWritesNothing) {
  TwoSignalController controller;
  const SimulationLog log = run(controller);
  ASSERT_EQ(log.samples(), 51);
  EXPECT_EQ(log.signal_names(), (std::vector<std::string>{"twice_time", "unwritten"}));
  const SimulationLog::Vector twice = log.signal("twice_time"), unwritten = log.signal("unwritten");
  for (Eigen::Index k = 0; k < log.samples(); ++k) {
    EXPECT_EQ(twice[k], 2.0 * log.time[k]) << k;
    EXPECT_TRUE(std::isnan(unwritten[k])) << k;
  }
  try {
    log.signal("missing");
    ADD_FAILURE() << "no error for a missing signal";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(
        error.what(),
        "the controller logged no signal named 'missing'; it logged: twice_time, unwritten");
  }
}

TEST(SimulationLog, TheTravelIsTheWheelRadiusTimesTheAbsoluteWheelAngle) {
  TwoSignalController controller;
  const SimulationLog log = run(controller);
  const double radius = PlantParams::paper().robot.wheel_radius;
  for (Eigen::Index k = 0; k < log.samples(); ++k) {
    EXPECT_EQ(log.wheel_position[k], radius * (log.q(k, kWheel) + log.q(k, kBody))) << k;
  }
}

TEST(SimulationLog, CopiesMovesAndTruncationKeepTheSignalsAndTheirNames) {
  TwoSignalController controller;
  SimulationLog log = run(controller);
  const SimulationLog copy = log;
  EXPECT_EQ(copy.signal_names(), log.signal_names());
  EXPECT_NE(copy.signal("twice_time").data(), log.signal("twice_time").data());
  EXPECT_EQ(copy.signal("twice_time")[50], log.signal("twice_time")[50]);
  SimulationLog moved = std::move(log);
  EXPECT_EQ(log.signal_count(), 0);  // NOLINT(bugprone-use-after-move): the state is specified
  EXPECT_EQ(log.outputs().cols(), SimulationLog::kPlantOutputs);  // NOLINT(bugprone-use-after-move)
  moved.truncate(10);
  EXPECT_EQ(moved.signal("twice_time").size(), 10);
  EXPECT_EQ(moved.signal("twice_time")[9], copy.signal("twice_time")[9]);
  EXPECT_EQ(moved.outputs().rows(), 10);
}

TEST(PaperController, DeclaresItsSignalsAndWritesOneValueForEach) {
  PaperControllerConfig config;
  config.model = PlantParams::paper().robot;
  PaperController controller(config);
  const std::vector<std::string> names = controller.signal_names();
  ASSERT_EQ(names.size(), 19u);
  EXPECT_EQ(names.front(), "reference_position");
  EXPECT_EQ(names.back(), "load_integral");  // (53)'s x^ref, ẋ^ref, then θ̈d, σ and I last
  // The four that were logged and read by nothing, and the COG (written, never read), are gone.
  for (const char* removed : {"reference_velocity", "wheel_acceleration_command",
                              "wheel_velocity_command", "wheel_acceleration_reference", "cog"}) {
    EXPECT_EQ(std::count(names.begin(), names.end(), removed), 0) << removed;
  }
  Eigen::VectorXd wrong(13);
  EXPECT_THROW(controller.write_signals(wrong), std::invalid_argument);

  const SimulationLog log = run(controller, 0.5);
  ASSERT_EQ(log.signal_names(), names);
  // Before the motion starts (2 s) there is no reference (nor its clock); the COG command is the
  // upright second pendulum (x = 0, z > 0); every other signal is written at every sample.
  EXPECT_TRUE((log.signal("reference_position").array().isNaN()).all());
  EXPECT_TRUE((log.signal("reference_clock_rate").array().isNaN()).all());
  EXPECT_TRUE((log.signal("load_integral").array().isNaN()).all());
  EXPECT_TRUE((log.signal("cog_command_x").array() == 0.0).all());
  EXPECT_TRUE((log.signal("cog_command_z").array() > 0.1).all());
  for (const std::string& name : names) {
    if (name == "reference_position" || name == "reference_clock_rate" || name == "load_integral")
      continue;
    EXPECT_TRUE(log.signal(name).allFinite()) << name;
  }
  // F_env is τ̂_reac / R, as documented.
  const double radius = config.model.wheel_radius;
  for (Eigen::Index k = 0; k < log.samples(); ++k) {
    EXPECT_EQ(log.signal("environment_force_estimate")[k],
              log.signal("reaction_torque_estimate")[k] / radius)
        << k;
  }
}

}  // namespace
}  // namespace twowheel
