#include "twowheel/control/paper_controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>

#include "twowheel/core/errors.hpp"
#include "twowheel/model/virtual_pendulum.hpp"

namespace twowheel {

const char* to_string(ObstacleReference reference) {
  switch (reference) {
    case ObstacleReference::acceleration:
      return "acceleration";
    case ObstacleReference::motion:
      return "motion";
    case ObstacleReference::compliance:
      return "compliance";
  }
  return "?";
}

ObstacleReference obstacle_reference_from_string(const std::string& text, const char* field) {
  for (ObstacleReference reference : {ObstacleReference::acceleration, ObstacleReference::motion,
                                      ObstacleReference::compliance}) {
    if (text == to_string(reference)) return reference;
  }
  throw std::invalid_argument(
      std::string(field) + " must be 'acceleration', 'motion' or 'compliance', got '" + text + "'");
}

void PaperControllerConfig::validate() const {
  require_positive(sample_time, "sample_time");
  model.validate();
  balance.validate();
  wheel.validate();
  compliance.validate();
  arm.validate();
  motion.validate();
  motion_gains.validate();
  for (int j = 0; j < 4; ++j) {
    const std::string index = "[" + std::to_string(j) + "]";
    require_non_negative(nominal_inertias[j], ("nominal_inertias" + index).c_str());
    require_positive(nominal_torque_constants[j], ("nominal_torque_constants" + index).c_str());
    if (!(current_limits[j] > 0.0)) {
      throw std::invalid_argument("current_limits" + index + " must be > 0, got " +
                                  format_value(current_limits[j]));
    }
  }
  rtob_friction.validate("rtob_friction");
  // The observers check their gain·sample_time range themselves; check here to name them.
  validate_observer_timing(dob_gain, sample_time, "dob_gain");
  validate_observer_timing(rtob_gain, sample_time, "rtob_gain");
  validate_observer_timing(arm.workspace_gain, sample_time, "arm.workspace_gain");
  validate_differentiator_cutoff(differentiator_cutoff, sample_time, "differentiator_cutoff");
  validate_differentiator_cutoff(arm.body_acceleration_cutoff, sample_time,
                                 "arm.body_acceleration_cutoff");
}

PaperControllerConfig PaperControllerConfig::robot_design() {
  PaperControllerConfig config;
  config.balance = BalanceGains::robot_default();
  config.pseudo_differentiation = true;
  config.differentiator_cutoff = 100.0;
  config.wheel_reaction_lean = true;
  config.motion_gains = MotionGains::robot_design();
  return config;
}

PaperControllerConfig PaperControllerConfig::robot_design_without_integral() {
  PaperControllerConfig config = robot_design();
  config.motion_gains = MotionGains::robot_design_without_integral();
  return config;
}

PaperControllerConfig PaperControllerConfig::cart_model_design() {
  PaperControllerConfig config;
  const RobotParams nominal;
  config.balance =
      BalanceGains::default_design(nominal.wheel_radius, nominal.body_length, nominal.gravity);
  config.pseudo_differentiation = false;
  config.wheel_reaction_lean = false;
  config.motion_gains = MotionGains::cart_model_default();
  return config;
}

PaperControllerConfig PaperControllerConfig::paper_printed() {
  PaperControllerConfig config = cart_model_design();
  config.balance = BalanceGains::paper_printed();
  return config;
}

PaperController::PaperController(const PaperControllerConfig& config)
    : config_(config), model_(config.model) {
  config_.validate();
}

namespace {
constexpr int kMotorJoint[4] = {kWheel, kArm1, kArm2, kArm3};

// In the order write_signals() fills them; units in paper_controller.hpp.
constexpr const char* kSignalNames[] = {"reference_position",
                                        "body_angle_command",
                                        "wheel_position_command",
                                        "reaction_torque_estimate",
                                        "environment_force_estimate",
                                        "compliance_position",
                                        "disturbance_estimate_wheel",
                                        "disturbance_estimate_arm_1",
                                        "disturbance_estimate_arm_2",
                                        "disturbance_estimate_arm_3",
                                        "cog_command_x",
                                        "cog_command_z",
                                        "pendulum_length",
                                        "pendulum_angle",
                                        "wheel_reference_position",
                                        "wheel_reference_velocity",
                                        "pendulum_acceleration",
                                        "reference_clock_rate",
                                        "load_integral"};
constexpr Eigen::Index kSignalCount = sizeof(kSignalNames) / sizeof(kSignalNames[0]);
}  // namespace

std::vector<std::string> PaperController::signal_names() const {
  return std::vector<std::string>(std::begin(kSignalNames), std::end(kSignalNames));
}

void PaperController::write_signals(SignalValues values) const {
  if (values.size() != kSignalCount) {
    throw std::invalid_argument("values must have " + std::to_string(kSignalCount) +
                                " entries (one per signal name), got " +
                                std::to_string(values.size()));
  }
  const LoggedSignals& s = signals_;
  values.head<6>() << s.reference_position, s.body_angle_command, s.wheel_position_command,
      s.reaction_torque_estimate, s.environment_force_estimate, s.compliance_position;
  values.segment<4>(6) = s.disturbance_estimates;
  values.segment<2>(10) = s.cog_command;
  values.segment<2>(12) << s.pendulum_length, s.pendulum_angle;
  values.tail<5>() << s.wheel_reference_position, s.wheel_reference_velocity,
      s.pendulum_acceleration, s.reference_clock_rate, s.load_integral;
}

void PaperController::reset(const Measurement& m) {
  require_finite(m.q, "q");
  require_finite(m.dq, "dq");
  const RobotParams& p = model_.params();
  const double ts = config_.sample_time;
  posture_ = m.q.tail<3>();

  // Nominal inertias: the inertia each motor feels with all other joints free, at the
  // initial arm posture and an upright body.
  Vector5 nominal_q = m.q;
  nominal_q[kBody] = 0.0;
  const Matrix5 inverse = model_.mass_matrix(nominal_q).inverse();
  for (int j = 0; j < 4; ++j) {
    nominal_inertias_[j] = config_.nominal_inertias[j] > 0.0
                               ? config_.nominal_inertias[j]
                               : 1.0 / inverse(kMotorJoint[j], kMotorJoint[j]);
    if (!(std::isfinite(nominal_inertias_[j]) && nominal_inertias_[j] > 0.0)) {
      // An automatic Mn from a mass matrix too ill-conditioned to invert (e.g. a body_mass of
      // 1e308 next to 1 kg links): a numerical failure, not a value the caller passed.
      throw SimulationError(
          "PaperController.reset: the automatic nominal_inertias[" + std::to_string(j) +
          "] = 1 / (M^-1)_jj of the controller's model is " + format_value(nominal_inertias_[j]) +
          " (its mass matrix cannot be inverted accurately at the initial "
          "posture); give nominal_inertias explicitly or check the model's masses");
    }
    motors_[j].emplace(DisturbanceObserver(config_.dob_gain, nominal_inertias_[j],
                                           config_.nominal_torque_constants[j], ts),
                       config_.current_limits[j], config_.disturbance_compensation);
    motors_[j]->reset(m.dq[kMotorJoint[j]]);
  }
  rtob_.emplace(config_.rtob_gain, nominal_inertias_[0], config_.nominal_torque_constants[0], ts,
                config_.rtob_friction);
  rtob_->reset(m.dq[kWheel]);

  balance_.emplace(config_.balance, ts);
  balance_->reset(m.q[kWheel] + m.q[kBody], m.dq[kWheel] + m.dq[kBody]);
  wheel_.emplace(config_.wheel, config_.compliance, ts);
  Vector3 weights(nominal_inertias_[1], nominal_inertias_[2], nominal_inertias_[3]);
  arm_.emplace(config_.arm, weights, ts, posture_);
  arm_->reset(model_, m.q, m.dq);

  start_position_ = p.wheel_radius * (m.q[kWheel] + m.q[kBody]);
  // (53)'s x^ref starts where the wheel is, at its rate.
  wheel_reference_ = Vector2(start_position_, p.wheel_radius * (m.dq[kWheel] + m.dq[kBody]));
  motion_reference_ = wheel_reference_;
  motion_started_ = false;
  reference_.emplace(config_.motion, config_.motion_gains.tracking_error_bound, ts);
  load_integral_.emplace(config_.motion_gains, ts);
  const Vector2 nominal_cog = model_.cog(nominal_q);
  cog_height_ = nominal_cog.y();
  cog_lean_offset_ = std::atan2(nominal_cog.x(), nominal_cog.y());
  // The steady lean at a constant travel acceleration a: with every joint's acceleration but
  // the wheel's zero (θ̈w = a/R relative to the body) and no velocity terms (the mass matrix
  // does not depend on θw and the arm is still), the passive θ0 row of (4) is
  // M10·a/R + G1 = 0, G1 = −g·Σm·x_COG. With the arm's COG task the arm's COG stays above the
  // shoulder, x_COG·Σm = Σm·l0·sin θ0; with the joints held the whole COG turns with the body,
  // x_COG = |COG|·sin(θ0 + β0). The cart model (13) has Σm·z_COG in place of M10/R.
  const double carried_mass = p.body_mass + p.link_masses[0] + p.link_masses[1] + p.link_masses[2];
  const double lever = config_.arm_cog_control ? p.body_length : nominal_cog.norm();
  lean_gain_ = model_.mass_matrix(nominal_q)(kBody, kWheel) /
               (p.wheel_radius * p.gravity * carried_mass * lever);
  for (int j = 0; j < 5; ++j) {
    acceleration_filters_[j].emplace(config_.differentiator_cutoff, ts);
    acceleration_filters_[j]->reset(m.dq[j]);
  }
  pendulum_rate_filter_.emplace(config_.differentiator_cutoff, ts);
  pendulum_acceleration_filter_.emplace(config_.differentiator_cutoff, ts);
  arm_cog_command_ = Vector2(0.0, model_.arm_cog(nominal_q).norm());
  const VirtualPendulumState vdip = virtual_pendulum(model_, m.q);
  pendulum_angle_ = vdip.angle;
  pendulum_rate_ = 0.0;
  pendulum_rate_filter_->reset(vdip.angle);
  pendulum_acceleration_filter_->reset(0.0);
  currents_.setZero();
  previous_ = m;
  anchor_ = model_.kinematics(m.q);
  started_ = true;
}

Vector4 PaperController::update(const Measurement& m) {
  if (!started_) reset(m);
  require_finite(m.q, "q");
  require_finite(m.dq, "dq");
  const double r = model_.params().wheel_radius;

  // Accelerations of the measured rates: pseudo-differentiated (the paper's "pseudo-
  // differentiator"), or the raw backward difference over the last interval.
  // The RTOB takes the raw difference: its τ_int enters before the RTOB's own g/(s + g), which
  // is its pseudo-differentiator (48), as the DOB's is; filtering it first would lag it twice.
  const Vector5 raw_acceleration = (m.dq - previous_.dq) / config_.sample_time;
  Vector5 acceleration = raw_acceleration;
  if (config_.pseudo_differentiation) {
    for (int j = 0; j < 5; ++j) acceleration[j] = acceleration_filters_[j]->update(m.dq[j]);
  }

  // One set of sines and cosines at q serves the whole update (the pendulum, the arm's COG
  // task); it and the interval's midpoint's come by angle addition from the anchor while q
  // stays within a series step of it.
  const LinkKinematics kinematics = model_.kinematics(m.q, anchor_);
  if (!kinematics.by_angle_addition) anchor_ = kinematics;

  // The travel R(θw + θ0) and its rate: the motion and wheel loops are closed on it.
  const Travel travel{r * (m.q[kWheel] + m.q[kBody]), r * (m.dq[kWheel] + m.dq[kBody])};
  const double body_command = motion_step(m.time, travel);
  wheel_step(m, raw_acceleration, acceleration, kinematics, travel, body_command);
  arm_step(m, kinematics);
  for (int j = 0; j < 4; ++j) signals_.disturbance_estimates[j] = motors_[j]->observer().estimate();
  previous_ = m;
  return currents_;
}

double PaperController::motion_step(double time, const Travel& travel) {
  const RobotParams& p = model_.params();
  // Motion outer loop: acceleration wanted → COG lean → body-angle command.
  const MotionGains& mg = config_.motion_gains;
  double x_ref = std::numeric_limits<double>::quiet_NaN(), v_ref = 0.0, wanted, integral = 0.0;
  if (time < config_.motion.start_time) {
    wanted = -mg.hold_velocity_gain * travel.velocity;  // balancing in place: only damp the drift
    motion_reference_ = Vector2(travel.position, travel.velocity);
  } else {
    if (!motion_started_) {
      motion_started_ = true;
      start_position_ = travel.position;  // the profile starts from where the robot stands
      reference_->start(travel.position);
    }
    // The reference waits while the robot lags it by more than the bound (MotionReference),
    // and the error the loop acts on is clamped to it: a robot held back does not wind up.
    const MotionSample ref = reference_->update(travel.position);
    x_ref = ref.position;
    v_ref = ref.velocity;
    motion_reference_ = Vector2(x_ref, v_ref);
    const double error =
        std::clamp(x_ref - travel.position, -mg.tracking_error_bound, mg.tracking_error_bound);
    wanted =
        ref.acceleration + mg.position_gain * error + mg.velocity_gain * (v_ref - travel.velocity);
    signals_.reference_clock_rate = reference_->clock_rate();
    // The load integral on top of the clipped PD part: it holds a steady load and pushes while
    // held, within its own limit max_push (LoadIntegrator); it is advanced after its use.
    integral = load_integral_->value();
    signals_.load_integral = integral;
    // Released, the robot is measured against the speed commanded, the profile's (σ = 1), not
    // the waiting reference's: a robot rolling back to an edge it is held at is not released.
    const double commanded =
        config_.motion.evaluate(config_.motion.start_time + reference_->profile_time()).velocity;
    load_integral_->update(error, travel.velocity - commanded);
  }
  wanted = std::clamp(wanted, -mg.max_acceleration, mg.max_acceleration) + integral;
  // An inverted pendulum accelerates by leaning its COG forward by z·a/g. With the COG task
  // the arm's COG stays above the shoulder and the body leans; the lean that moves the whole
  // COG by z·a/g is a·z / (g·l0): a lean θ0 moves the carried COG by l0·θ0 ((m0 + M1) l0 θ0
  // over m0 + M1).
  // With the arm's joints held, the lean also corrects the COG offset of the arm's posture.
  // With the wheel's reaction: the steady lean for `wanted`, less the lag the balance law (15)
  // needs to ask for that acceleration, θ̈w = Kpd (θ0 − θ0_cmd) = a/R.
  const double lean = config_.wheel_reaction_lean
                          ? std::asin(std::clamp(lean_gain_ * wanted, -1.0, 1.0)) -
                                wanted / (p.wheel_radius * config_.balance.kpd)
                          : std::atan2(wanted * cog_height_, p.gravity * p.body_length);
  const double body_command = config_.arm_cog_control ? lean : lean - cog_lean_offset_;
  signals_.reference_position = x_ref;
  signals_.body_angle_command = body_command;
  return body_command;
}

void PaperController::wheel_step(const Measurement& m, const Vector5& raw_acceleration,
                                 const Vector5& acceleration, const LinkKinematics& kinematics,
                                 const Travel& travel, double body_command) {
  const RobotParams& p = model_.params();
  const double ts = config_.sample_time, r = p.wheel_radius;
  // Reaction torque observer on the wheel motor (48)-(49), F_env of (23), from the current
  // held over the last interval.
  double interactive = 0.0;
  if (config_.rtob_interactive_torque) {
    const LinkKinematics midpoint = model_.kinematics(0.5 * (m.q + previous_.q), anchor_);
    interactive = model_.interactive_torque(midpoint, 0.5 * (m.dq + previous_.dq), raw_acceleration,
                                            kWheel, nominal_inertias_[0]);
  }
  rtob_->update(currents_[0], m.dq[kWheel], interactive);
  const double environment_force = rtob_->environment_force(r);

  // Virtual double pendulum and the interactive term of (15).
  const VirtualPendulumState vdip = virtual_pendulum(model_, kinematics);
  double pendulum_rate, pendulum_acceleration;
  if (config_.pseudo_differentiation) {
    pendulum_rate = pendulum_rate_filter_->update(vdip.angle);
    pendulum_acceleration = pendulum_acceleration_filter_->update(pendulum_rate);
  } else {  // the double backward difference, a gain of 1/Ts² on the angle's noise
    pendulum_rate = (vdip.angle - pendulum_angle_) / ts;
    pendulum_acceleration = (pendulum_rate - pendulum_rate_) / ts;
  }
  pendulum_angle_ = vdip.angle;
  pendulum_rate_ = pendulum_rate;
  const double interaction = config_.pendulum_interaction
                                 ? vdip.arm_mass * vdip.length * pendulum_acceleration /
                                       ((p.body_mass + vdip.arm_mass) * r)
                                 : 0.0;

  // Balance (15), command integration (18)-(21), compliant wheel PD (25).
  const double wheel_command =
      balance_->update(m.q[kBody], m.dq[kBody], body_command, 0.0, interaction);
  const double x_cmd = r * balance_->angle_command(), v_cmd = r * balance_->rate_command();
  const double x_ddot_ref = wheel_->update(x_cmd, v_cmd, r * wheel_command, travel.position,
                                           travel.velocity, environment_force);
  // The loop is closed on the travel R(θw + θ0); the motor turns θw relative to the body.
  const double motor_reference = x_ddot_ref / r - acceleration[kBody];
  currents_[0] = motors_[0]->update(motor_reference, m.dq[kWheel]);

  // (53): x^ref = ∫ẋ^ref dt, ẋ^ref = ∫ẍ^ref, the wheel's acceleration reference held over the
  // interval (zero-order hold, so the integration is exact). Published at t_k, then advanced;
  // or the motion loop's reference, or the compliance-moved command (ObstacleReference).
  Vector2 published = wheel_reference_;
  if (config_.obstacle_reference == ObstacleReference::motion) {
    published = motion_reference_;
  } else if (config_.obstacle_reference == ObstacleReference::compliance) {
    published =
        Vector2(x_cmd - wheel_->compliance_position(), v_cmd - wheel_->compliance_velocity());
  }
  signals_.wheel_reference_position = published[0];
  signals_.wheel_reference_velocity = published[1];
  wheel_reference_ +=
      Vector2(ts * wheel_reference_[1] + 0.5 * ts * ts * x_ddot_ref, ts * x_ddot_ref);

  signals_.wheel_position_command = x_cmd;
  signals_.reaction_torque_estimate = rtob_->estimate();
  signals_.environment_force_estimate = environment_force;
  signals_.compliance_position = wheel_->compliance_position();
  signals_.pendulum_length = vdip.length;
  signals_.pendulum_angle = vdip.angle;
  signals_.pendulum_acceleration = pendulum_acceleration;
}

void PaperController::arm_step(const Measurement& m, const LinkKinematics& kinematics) {
  // Arm: COG task (or a joint hold), then DOB acceleration control of each joint.
  Vector3 arm_reference;
  if (config_.arm_cog_control) {
    arm_reference = arm_->update(model_, kinematics, m.dq, arm_cog_command_, Vector2::Zero());
  } else {
    arm_reference = config_.arm.khp * (posture_ - m.q.tail<3>()) - config_.arm.khv * m.dq.tail<3>();
  }
  for (int i = 0; i < 3; ++i) {
    currents_[1 + i] = motors_[1 + i]->update(arm_reference[i], m.dq[kArm1 + i]);
  }
  signals_.cog_command = arm_cog_command_;
}

}  // namespace twowheel
