#include "twowheel/control/arm_cog_controller.hpp"

#include <Eigen/LU>
#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void ArmCogGains::validate() const {
  require_non_negative(khp, "khp");
  require_non_negative(khv, "khv");
  require_non_negative(null_damping, "null_damping");
  require_non_negative(null_stiffness, "null_stiffness");
  require_positive(workspace_gain, "workspace_gain");
  require_positive(body_acceleration_cutoff, "body_acceleration_cutoff");
}

Eigen::Matrix<double, 3, 2> weighted_pseudo_inverse(const Eigen::Matrix<double, 2, 3>& jacobian,
                                                    const Vector3& weights) {
  require_finite(jacobian, "jacobian");
  require_finite(weights, "weights");
  for (int i = 0; i < 3; ++i) {
    if (!(weights[i] > 0.0)) {
      throw std::invalid_argument("weights must all be > 0, got " + format_value(weights[i]) +
                                  " at index " + std::to_string(i));
    }
  }
  const Eigen::Matrix<double, 3, 2> weighted =
      weights.cwiseInverse().asDiagonal() * jacobian.transpose();
  const Eigen::Matrix2d gram = jacobian * weighted;
  const Eigen::Matrix<double, 3, 2> result = weighted * gram.inverse();
  if (!all_finite(result)) {  // a singular Gram matrix inverts to inf/NaN
    throw std::invalid_argument(
        "jacobian must have rank 2 (J W^-1 J^T invertible), got a "
        "singular one: J W^-1 J^T has no finite inverse");
  }
  return result;
}

ArmCogController::ArmCogController(const ArmCogGains& gains, const Vector3& weights,
                                   double sample_time, const Vector3& posture_command)
    : gains_(gains),
      weights_(weights),
      sample_time_(sample_time),
      posture_command_(posture_command),
      observer_(checked_observer(gains, sample_time)),
      body_acceleration_filter_(checked_differentiator(gains, sample_time)) {
  require_finite(posture_command, "posture_command");
  weighted_pseudo_inverse(Eigen::Matrix<double, 2, 3>::Identity(), weights_);  // validates
}

WorkspaceObserver ArmCogController::checked_observer(const ArmCogGains& gains, double sample_time) {
  // Before the observer is built, so that its range check names the gain as the caller knows it.
  gains.validate();
  validate_observer_timing(gains.workspace_gain, sample_time, "workspace_gain");
  return WorkspaceObserver(gains.workspace_gain, sample_time);
}

PseudoDifferentiator ArmCogController::checked_differentiator(const ArmCogGains& gains,
                                                              double sample_time) {
  validate_differentiator_cutoff(gains.body_acceleration_cutoff, sample_time,
                                 "body_acceleration_cutoff");
  return PseudoDifferentiator(gains.body_acceleration_cutoff, sample_time);
}

void ArmCogController::reset(const RobotModel& model, const Vector5& q, const Vector5& dq) {
  require_finite(dq, "dq");  // q is checked by the model
  cog_ = model.arm_cog(q);
  cog_velocity_ = model.arm_cog_jacobian(q) * dq;
  observer_.reset(cog_velocity_);
  reference_.setZero();
  body_acceleration_filter_.reset(dq[kBody]);
}

Vector3 ArmCogController::update(const RobotModel& model, const Vector5& q, const Vector5& dq,
                                 const Vector2& cog_command, const Vector2& cog_velocity_command) {
  return update(model, model.kinematics(q), dq, cog_command, cog_velocity_command);
}

Vector3 ArmCogController::update(const RobotModel& model, const LinkKinematics& kinematics,
                                 const Vector5& dq, const Vector2& cog_command,
                                 const Vector2& cog_velocity_command) {
  // The kinematics were built from a checked q; the rest is checked here (no allocation).
  require_finite(dq, "dq");
  require_finite(cog_command, "cog_command");
  require_finite(cog_velocity_command, "cog_velocity_command");
  const Vector5& q = kinematics.q;
  const Eigen::Matrix<double, 2, kNumCoordinates> jacobian = model.arm_cog_jacobian(kinematics);
  cog_ = model.arm_cog(kinematics);
  cog_velocity_ = jacobian * dq;
  const Eigen::Matrix<double, 2, 3> arm_jacobian = jacobian.rightCols<3>();
  const Vector2 error_reference =
      gains_.khp * (cog_command - cog_) + gains_.khv * (cog_velocity_command - cog_velocity_);
  // The observer compares what was asked over the last interval with what the COG did.
  const Vector2 shortfall = observer_.update(reference_, cog_velocity_);
  // θ̈0 pseudo-differentiated, not the raw backward difference (a gain of 1/Ts on the gyro's
  // noise); advanced every sample so that switching the observer off finds it current.
  const double body_acceleration = body_acceleration_filter_.update(dq[kBody]);
  if (gains_.use_workspace_observer) {
    reference_ = error_reference + shortfall;
  } else {
    reference_ = error_reference - model.arm_cog_acceleration_bias(kinematics, dq) -
                 jacobian.col(kBody) * body_acceleration;
  }
  const Eigen::Matrix<double, 3, 2> pinv = weighted_pseudo_inverse(arm_jacobian, weights_);
  const Vector3 arm_q = q.tail<3>(), arm_dq = dq.tail<3>();
  Vector3 null_motion =
      gains_.null_damping * (-arm_dq) + gains_.null_stiffness * (posture_command_ - arm_q);
  if (gains_.project_null_space) {
    null_motion = (Eigen::Matrix3d::Identity() - pinv * arm_jacobian) * null_motion;
  }
  return pinv * reference_ + null_motion;
}

}  // namespace twowheel
