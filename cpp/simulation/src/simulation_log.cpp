#include "twowheel/simulation/simulation_log.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <new>
#include <stdexcept>
#include <utility>

namespace twowheel {

namespace {

// Built before main(), so no run pays for them (tests/cpp/no_allocation_test counts a run's
// allocations).
const std::vector<std::string> kStateLabels{"theta_w",  "theta_0",  "theta_1",  "theta_2",
                                            "theta_3",  "dtheta_w", "dtheta_0", "dtheta_1",
                                            "dtheta_2", "dtheta_3"};
const std::vector<std::string> kInputLabels{"current_wheel", "current_arm_1", "current_arm_2",
                                            "current_arm_3"};
// In the order seat() places the views: measured_q, measured_dq, motor_torques,
// wheel_position, wheel_force, wheel_centre, floor_force, the floor's three scalars, wedged,
// cog, arm_cog, wheel_load_force.
const std::vector<std::string> kPlantOutputLabels = [] {
  std::vector<std::string> all;
  for (const std::string& state : kStateLabels) all.push_back("measured_" + state);
  for (const char* motor : {"wheel", "arm_1", "arm_2", "arm_3"}) {
    all.push_back(std::string("motor_torque_") + motor);
  }
  for (const char* name :
       {"wheel_position", "wheel_force", "wheel_centre_x", "wheel_centre_z", "floor_force_x",
        "floor_force_z", "floor_normal_force", "floor_tangential_force", "floor_axle_torque",
        "wedged", "cog_x", "cog_z", "arm_cog_x", "arm_cog_z", "wheel_load_force"}) {
    all.emplace_back(name);
  }
  assert(static_cast<Eigen::Index>(all.size()) == SimulationLog::kPlantOutputs);
  return all;
}();

}  // namespace

const std::vector<std::string>& SimulationLog::state_labels() { return kStateLabels; }
const std::vector<std::string>& SimulationLog::input_labels() { return kInputLabels; }
const std::vector<std::string>& SimulationLog::plant_output_labels() { return kPlantOutputLabels; }

std::vector<std::string> SimulationLog::output_labels() const {
  std::vector<std::string> labels = plant_output_labels();
  labels.insert(labels.end(), signal_names_.begin(), signal_names_.end());
  return labels;
}

namespace {

// A controller's signal names must label the outputs unambiguously.
void check_signal_names(const std::vector<std::string>& names) {
  const auto reserved = [](const std::string& name) {
    for (const auto* labels : {&SimulationLog::state_labels(), &SimulationLog::input_labels(),
                               &SimulationLog::plant_output_labels()}) {
      if (std::find(labels->begin(), labels->end(), name) != labels->end()) return true;
    }
    return name == "time";
  };
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string where = "signal_names()[" + std::to_string(i) + "]";
    if (names[i].empty()) throw std::invalid_argument(where + " must not be empty");
    if (reserved(names[i])) {
      throw std::invalid_argument(where + " = '" + names[i] +
                                  "' is a label of the log's own (states, inputs or the plant's "
                                  "outputs); name the controller's signal differently");
    }
    const auto first = std::find(names.begin(), names.end(), names[i]);
    if (first != names.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw std::invalid_argument(where + " = '" + names[i] + "' repeats signal_names()[" +
                                  std::to_string(first - names.begin()) + "]");
    }
  }
}

}  // namespace

SimulationLog::SimulationLog(Eigen::Index samples, std::vector<std::string> signal_names)
    : capacity_(samples), signal_names_(std::move(signal_names)) {
  if (samples < 0) {
    throw std::invalid_argument("samples must be >= 0, got " + std::to_string(samples));
  }
  check_signal_names(signal_names_);
  storage_.reset(new double[static_cast<std::size_t>(samples * channel_count())]);
  seat(samples);
}

SimulationLog::SimulationLog(const SimulationLog& other)
    : SimulationLog(other.capacity_, other.signal_names_) {
  std::copy(other.storage_.get(), other.storage_.get() + capacity_ * channel_count(),
            storage_.get());
  seat(other.samples());
  copy_scalars(other);
}

SimulationLog::SimulationLog(SimulationLog&& other) noexcept
    : storage_(std::move(other.storage_)),
      capacity_(other.capacity_),
      signal_names_(std::move(other.signal_names_)) {
  copy_scalars(other);
  const Eigen::Index rows = other.samples();
  other.capacity_ = 0;
  other.signal_names_.clear();
  other.seat(0);
  seat(rows);
}

SimulationLog& SimulationLog::operator=(SimulationLog other) noexcept {
  const Eigen::Index rows = other.samples();
  storage_ = std::move(other.storage_);
  capacity_ = other.capacity_;
  signal_names_ = std::move(other.signal_names_);
  other.capacity_ = 0;
  other.signal_names_.clear();
  other.seat(0);
  seat(rows);
  copy_scalars(other);
  return *this;
}

void SimulationLog::write(Eigen::Index k, const LogSample& sample) {
  // A sample's channels are contiguous, in seat()'s order: one cursor writes them in sequence.
  // Through the 18 views, each with its run-time stride, the same stores took about four
  // times the instructions (callgrind; simulation_log_test:
  // AWrittenSampleReadsBackThroughEveryView).
  double* const first = storage_.get() + k * channel_count();
  double* out = first;
  const auto put = [&out](const auto& values) {
    for (Eigen::Index i = 0; i < values.size(); ++i) *out++ = values[i];
  };
  *out++ = sample.time;
  put(sample.q);
  put(sample.dq);
  put(sample.currents);
  put(sample.measurement.q);
  put(sample.measurement.dq);
  put(sample.motor_torques);
  *out++ = sample.wheel_position;
  *out++ = sample.wheel_force;
  put(sample.wheel_centre);
  put(sample.floor.force);
  *out++ = sample.floor.normal;
  *out++ = sample.floor.tangential;
  *out++ = sample.floor.axle_torque;
  *out++ = sample.wedged ? 1.0 : 0.0;
  put(sample.cog);
  put(sample.arm_cog);
  *out++ = sample.wheel_load_force;
  assert(out == first + kFixedChannels);
  (void)first;
}

void SimulationLog::write_signals(Eigen::Index k, const Controller& controller) {
  if (signal_count() == 0) return;
  Eigen::Map<Eigen::VectorXd> values(controller_signals.row(k).data(), signal_count());
  values.setConstant(std::numeric_limits<double>::quiet_NaN());
  controller.write_signals(values);
}

void SimulationLog::copy_scalars(const SimulationLog& other) {
  fell = other.fell;
  fall_time = other.fall_time;
  left_floor = other.left_floor;
  left_floor_time = other.left_floor_time;
  impact_count = other.impact_count;
  impact_energy_loss = other.impact_energy_loss;
  hops = other.hops;
  sample_time = other.sample_time;
  plant_step = other.plant_step;
}

void SimulationLog::truncate(Eigen::Index rows) {
  if (rows < 0 || rows > samples()) {
    throw std::invalid_argument("samples must be in 0.." + std::to_string(samples()) + ", got " +
                                std::to_string(rows));
  }
  seat(rows);
}

SimulationLog::Table SimulationLog::channels(Eigen::Index first, Eigen::Index count) const {
  double* start = storage_ ? storage_.get() + first : nullptr;
  return Table(start, samples(), count, Eigen::OuterStride<>(channel_count()));
}

SimulationLog::Vector SimulationLog::signal(const std::string& name) const {
  const auto found = std::find(signal_names_.begin(), signal_names_.end(), name);
  if (found == signal_names_.end()) {
    std::string known;
    for (const std::string& n : signal_names_) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("the controller logged no signal named '" + name +
                                "'; it logged: " + (known.empty() ? "none" : known));
  }
  const Eigen::Index channel = kFixedChannels + (found - signal_names_.begin());
  return Vector(storage_ ? storage_.get() + channel : nullptr, samples(),
                Eigen::InnerStride<>(channel_count()));
}

void SimulationLog::seat(Eigen::Index rows) {
  // Channel after channel within a sample; a view starts at its first channel's offset and
  // steps a whole sample (`stride` doubles) from row to row, so truncation keeps the first
  // `rows` samples in place.
  double* const base = storage_.get();
  const Eigen::Index stride = channel_count();
  Eigen::Index next = 0;  // the next view's first channel
  const auto vector = [&](Vector& v) {
    // Re-seating a Map is placement new (Eigen's documented way).
    new (&v) Vector(base ? base + next : nullptr, rows, Eigen::InnerStride<>(stride));
    next += 1;
  };
  const auto table = [&](Table& t, Eigen::Index columns) {
    new (&t) Table(base ? base + next : nullptr, rows, columns, Eigen::OuterStride<>(stride));
    next += columns;
  };
  vector(time);
  table(q, 5);
  table(dq, 5);
  table(currents, 4);
  // The plant's outputs, in the order of plant_output_labels().
  table(measured_q, 5);
  table(measured_dq, 5);
  table(motor_torques, 4);
  vector(wheel_position);
  vector(wheel_force);
  table(wheel_centre, 2);
  table(floor_force, 2);
  for (Vector* v : {&floor_normal_force, &floor_tangential_force, &floor_axle_torque, &wedged}) {
    vector(*v);
  }
  table(cog, 2);
  table(arm_cog, 2);
  vector(wheel_load_force);
  table(controller_signals, signal_count());
  // Every channel has its place: channel_count() counts them.
  assert(next == stride);
}

}  // namespace twowheel
