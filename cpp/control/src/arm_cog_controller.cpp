#include "twowheel/control/arm_cog_controller.hpp"

#include <Eigen/LU>

#include "twowheel/core/errors.hpp"

namespace twowheel {

void ArmCogGains::validate() const {
  require_non_negative(khp, "khp");
  require_non_negative(khv, "khv");
  require_non_negative(null_damping, "null_damping");
  require_non_negative(null_stiffness, "null_stiffness");
  require_positive(workspace_gain, "workspace_gain");
}

Eigen::Matrix<double, 3, 2> weighted_pseudo_inverse(const Eigen::Matrix<double, 2, 3>& jacobian,
                                                    const Vector3& weights) {
  require_finite(weights, "weights");
  if ((weights.array() <= 0.0).any()) {
    throw std::invalid_argument("weights must all be > 0");
  }
  const Eigen::Matrix<double, 3, 2> weighted = weights.cwiseInverse().asDiagonal() *
                                               jacobian.transpose();
  const Eigen::Matrix2d gram = jacobian * weighted;
  return weighted * gram.inverse();
}

ArmCogController::ArmCogController(const ArmCogGains& gains, const Vector3& weights,
                                   double sample_time, const Vector3& posture_command)
    : gains_(gains),
      weights_(weights),
      sample_time_(sample_time),
      posture_command_(posture_command),
      observer_(gains.workspace_gain, sample_time) {
  gains_.validate();
  require_finite(posture_command, "posture_command");
  weighted_pseudo_inverse(Eigen::Matrix<double, 2, 3>::Identity(), weights_);  // validates
}

void ArmCogController::reset(const RobotModel& model, const Vector5& q, const Vector5& dq) {
  cog_ = model.arm_cog(q);
  cog_velocity_ = model.arm_cog_jacobian(q) * dq;
  observer_.reset(cog_velocity_);
  reference_.setZero();
  previous_body_rate_ = dq[kBody];
}

Vector3 ArmCogController::update(const RobotModel& model, const Vector5& q, const Vector5& dq,
                                 const Vector2& cog_command, const Vector2& cog_velocity_command) {
  return update(model, model.kinematics(q), dq, cog_command, cog_velocity_command);
}

Vector3 ArmCogController::update(const RobotModel& model, const LinkKinematics& kinematics,
                                 const Vector5& dq, const Vector2& cog_command,
                                 const Vector2& cog_velocity_command) {
  const Vector5& q = kinematics.q;
  const Eigen::Matrix<double, 2, kNumCoordinates> jacobian = model.arm_cog_jacobian(kinematics);
  cog_ = model.arm_cog(kinematics);
  cog_velocity_ = jacobian * dq;
  const Eigen::Matrix<double, 2, 3> arm_jacobian = jacobian.rightCols<3>();
  const Vector2 error_reference =
      gains_.khp * (cog_command - cog_) + gains_.khv * (cog_velocity_command - cog_velocity_);
  // The observer compares what was asked over the last interval with what the COG did.
  const Vector2 shortfall = observer_.update(reference_, cog_velocity_);
  if (gains_.use_workspace_observer) {
    reference_ = error_reference + shortfall;
  } else {
    const double body_acceleration = (dq[kBody] - previous_body_rate_) / sample_time_;
    reference_ = error_reference - model.arm_cog_acceleration_bias(kinematics, dq) -
                 jacobian.col(kBody) * body_acceleration;
  }
  previous_body_rate_ = dq[kBody];
  const Eigen::Matrix<double, 3, 2> pinv = weighted_pseudo_inverse(arm_jacobian, weights_);
  const Vector3 arm_q = q.tail<3>(), arm_dq = dq.tail<3>();
  Vector3 null_motion = gains_.null_damping * (-arm_dq) +
                        gains_.null_stiffness * (posture_command_ - arm_q);
  if (gains_.project_null_space) {
    null_motion = (Eigen::Matrix3d::Identity() - pinv * arm_jacobian) * null_motion;
  }
  return pinv * reference_ + null_motion;
}

}  // namespace twowheel
