#include "twowheel/control/motion_command.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

// MotionProfile::evaluate for a profile known to be valid: a MotionReference validates its own
// copy once, at construction, instead of at its two evaluations a sample.
MotionSample evaluate_valid(const MotionProfile& profile, double t) {
  const double tau = t - profile.start_time;
  if (tau <= 0.0 || profile.speed == 0.0 || profile.distance == 0.0) return MotionSample{};
  const double v = std::abs(profile.speed), a = profile.acceleration;
  const double sign = profile.speed > 0 ? 1.0 : -1.0;
  double t_ramp = v / a, d_ramp = 0.5 * v * t_ramp;
  double v_peak = v;
  if (2.0 * d_ramp > profile.distance) {  // triangular profile: never reaches the speed
    t_ramp = std::sqrt(profile.distance / a);
    v_peak = a * t_ramp;
    d_ramp = 0.5 * profile.distance;
  }
  const double t_cruise = (profile.distance - 2.0 * d_ramp) / v_peak;
  double s = 0.0, ds = 0.0, dds = 0.0;
  if (tau < t_ramp) {
    s = 0.5 * a * tau * tau, ds = a * tau, dds = a;
  } else if (tau < t_ramp + t_cruise) {
    s = d_ramp + v_peak * (tau - t_ramp), ds = v_peak;
  } else if (tau < 2.0 * t_ramp + t_cruise) {
    const double r = 2.0 * t_ramp + t_cruise - tau;
    s = profile.distance - 0.5 * a * r * r, ds = a * r, dds = -a;
  } else {
    s = profile.distance;
  }
  return MotionSample{sign * s, sign * ds, sign * dds};
}

}  // namespace

MotionSample MotionProfile::evaluate(double t) const {
  // A NaN time fails every comparison below and would read as "stopped at the end".
  if (std::isnan(t)) throw std::invalid_argument("t must be a time in s, got nan");
  validate();  // the fields are public: a zero acceleration would give NaN ramps
  return evaluate_valid(*this, t);
}

void MotionProfile::validate() const {
  if (std::isnan(start_time) || start_time == -std::numeric_limits<double>::infinity()) {
    throw std::invalid_argument("motion.start_time must be a time in s (inf: never moves), got " +
                                format_value(start_time));
  }
  require_finite(speed, "motion.speed");
  require_positive(acceleration, "motion.acceleration");
  if (!(distance >= 0.0)) {  // +inf allowed: never stops
    throw std::invalid_argument("motion.distance must be >= 0 (inf: never stops), got " +
                                format_value(distance));
  }
}

double MotionGains::hold_acceleration(double velocity) const {
  validate();  // the fields are public, and std::clamp needs −max <= max
  require_finite(velocity, "velocity");
  return std::clamp(-hold_velocity_gain * velocity, -max_acceleration, max_acceleration);
}

double MotionGains::tracking_acceleration(const MotionSample& reference, double position,
                                          double velocity) const {
  validate();
  require_finite(reference.position, "reference.position");
  require_finite(reference.velocity, "reference.velocity");
  require_finite(reference.acceleration, "reference.acceleration");
  require_finite(position, "position");
  require_finite(velocity, "velocity");
  const double error =
      std::clamp(reference.position - position, -tracking_error_bound, tracking_error_bound);
  const double wanted = reference.acceleration + position_gain * error +
                        velocity_gain * (reference.velocity - velocity);
  return std::clamp(wanted, -max_acceleration, max_acceleration);
}

void MotionGains::validate() const {
  require_non_negative(position_gain, "motion_gains.position_gain");
  require_non_negative(velocity_gain, "motion_gains.velocity_gain");
  require_non_negative(hold_velocity_gain, "motion_gains.hold_velocity_gain");
  require_positive(max_acceleration, "motion_gains.max_acceleration");
  if (!(tracking_error_bound > 0.0)) {  // inf allowed: no bound
    throw std::invalid_argument(
        "motion_gains.tracking_error_bound must be > 0 m (inf: no bound), got " +
        format_value(tracking_error_bound));
  }
  require_non_negative(integral_gain, "motion_gains.integral_gain");
  require_non_negative(integral_release_gain, "motion_gains.integral_release_gain");
  require_non_negative(integral_release_margin, "motion_gains.integral_release_margin");
  require_non_negative(max_push, "motion_gains.max_push");
}

LoadIntegrator::LoadIntegrator(const MotionGains& gains, double sample_time)
    : integral_gain_(gains.integral_gain),
      release_gain_(gains.integral_release_gain),
      release_margin_(gains.integral_release_margin),
      max_push_(gains.max_push),
      sample_time_(sample_time) {
  gains.validate();
  require_positive(sample_time, "sample_time");
}

void LoadIntegrator::update(double error, double velocity_excess) {
  require_finite(error, "error");
  require_finite(velocity_excess, "velocity_excess");
  double next = value_ + sample_time_ * integral_gain_ * error;
  const double beyond_margin = std::abs(velocity_excess) - release_margin_;
  if (velocity_excess * value_ > 0.0 && beyond_margin > 0.0) {  // ahead, in the direction I pushes
    const double release = sample_time_ * release_gain_ * beyond_margin;
    next = value_ > 0.0 ? std::max(0.0, next - release) : std::min(0.0, next + release);
  }
  value_ = std::clamp(next, -max_push_, max_push_);
}

MotionGains MotionGains::cart_model_default() {
  MotionGains gains;
  gains.position_gain = 3.0;
  gains.velocity_gain = 4.0;
  gains.hold_velocity_gain = 0.1;
  gains.max_acceleration = 1.0;
  gains.tracking_error_bound = std::numeric_limits<double>::infinity();
  gains.integral_gain = 0.0;
  return gains;
}

MotionGains MotionGains::robot_design() {
  MotionGains gains;
  gains.position_gain = 1.0;
  gains.velocity_gain = 2.0;
  gains.hold_velocity_gain = 0.03;
  gains.max_acceleration = 0.3;
  gains.tracking_error_bound = 0.3;
  gains.integral_gain = 0.3;
  gains.integral_release_gain = 20.0;
  gains.integral_release_margin = 0.05;
  gains.max_push = 0.5;
  return gains;
}

MotionGains MotionGains::robot_design_without_integral() {
  MotionGains gains = robot_design();
  gains.integral_gain = 0.0;
  return gains;
}

MotionReference::MotionReference(const MotionProfile& profile, double error_bound,
                                 double sample_time)
    : profile_(profile), error_bound_(error_bound), sample_time_(sample_time) {
  profile_.validate();
  if (!(error_bound > 0.0)) {
    throw std::invalid_argument("error_bound must be > 0 m (inf: never waits), got " +
                                format_value(error_bound));
  }
  require_positive(sample_time, "sample_time");
}

void MotionReference::start(double position) {
  require_finite(position, "position");
  start_position_ = position;
  profile_time_ = 0.0;
  first_ = true;
  waiting_ = false;
}

MotionSample MotionReference::update(double position) {
  require_finite(position, "position");
  const double start = profile_.start_time;
  if (first_) {
    first_ = false;
    MotionSample sample = evaluate_valid(profile_, start);
    sample.position += start_position_;
    return sample;
  }
  // The clock's rate σ: 1 while the lag L (in the direction of travel) is at most b/2,
  // falling linearly to 0 at L = b; the reference moves at σ times the profile's velocity.
  const double direction = profile_.speed < 0.0 ? -1.0 : 1.0;
  const MotionSample now = evaluate_valid(profile_, start + profile_time_);
  const double lag = direction * (start_position_ + now.position - position);
  rate_ = std::isinf(error_bound_) ? 1.0 : std::clamp(2.0 * (1.0 - lag / error_bound_), 0.0, 1.0);
  waiting_ = rate_ < 1.0;
  profile_time_ += rate_ * sample_time_;
  MotionSample next = evaluate_valid(profile_, start + profile_time_);
  next.position += start_position_;
  next.velocity *= rate_;
  next.acceleration *= rate_;
  return next;
}

}  // namespace twowheel
