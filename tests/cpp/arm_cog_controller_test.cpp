// The arm's COG task (30)–(36): the task-space law (35), the joint map through the weighted
// pseudo-inverse (32)–(33), the null-space term (36) with and without the projector, and the
// workspace observer's compensation (Fig. 7), each against its closed form; and the checks.

#include "twowheel/control/arm_cog_controller.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "expect_invalid_argument.hpp"
#include "twowheel/model/robot_model.hpp"

namespace twowheel {
namespace {

constexpr double kTs = 1e-3;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Vector3 kWeights(0.15, 0.1, 0.06);  // kg·m², of the size of the arm's nominal inertias

Vector5 posture() { return (Vector5() << 0.2, 0.05, 0.8, -1.4, 0.6).finished(); }
Vector5 motion() { return (Vector5() << 0.5, -0.3, 0.4, 0.2, -0.6).finished(); }

ArmCogGains plain_gains() {
  ArmCogGains gains;
  gains.khp = 400.0;
  gains.khv = 40.0;
  gains.null_damping = 0.0;
  gains.null_stiffness = 0.0;
  gains.use_workspace_observer = false;
  return gains;
}

Eigen::Matrix<double, 2, 3> arm_columns(const RobotModel& model, const Vector5& q) {
  return model.arm_cog_jacobian(q).rightCols<3>();
}

// Without the observer, q̈_ref solves the task equation (30) for the arm joints:
// J_a q̈ + J̇q̇ + J_θ0 θ̈0 = K_hp (x_cmd − x) + K_hv (ẋ_cmd − ẋ), θ̈0 the measured θ̇0
// pseudo-differentiated: a step δ of θ̇0 over one interval gives (1 − e^{−g Ts}) δ / Ts.
TEST(ArmCogController, WithoutTheObserverTheTaskEquationHolds) {
  const RobotModel model;
  const Vector5 q = posture(), dq0 = motion();
  ArmCogController arm(plain_gains(), kWeights, kTs, q.tail<3>());
  arm.reset(model, q, dq0);
  Vector5 dq = dq0;
  dq[kBody] += 0.002;  // θ̈0 = 2 rad/s² over the interval
  const Vector2 command = model.arm_cog(q) + Vector2(0.01, -0.004), velocity_command(0.02, 0.0);
  const Vector3 ddq = arm.update(model, q, dq, command, velocity_command);

  const Eigen::Matrix<double, 2, 5> jacobian = model.arm_cog_jacobian(q);
  const Vector2 task =
      400.0 * (command - model.arm_cog(q)) + 40.0 * (velocity_command - jacobian * dq);
  const double body_acceleration = (1.0 - std::exp(-100.0 * kTs)) * 0.002 / kTs;
  EXPECT_NEAR(arm.body_acceleration(), body_acceleration, 1e-12 * body_acceleration);
  const Vector2 achieved = jacobian.rightCols<3>() * ddq + model.arm_cog_acceleration_bias(q, dq) +
                           jacobian.col(kBody) * body_acceleration;
  EXPECT_LT((achieved - task).norm(), 1e-10 * task.norm())
      << achieved.transpose() << " vs " << task.transpose();
  EXPECT_LT((arm.cog() - model.arm_cog(q)).norm(), 1e-15);
  EXPECT_LT((arm.cog_velocity() - jacobian * dq).norm(), 1e-14);
}

// θ̈0 is the measured θ̇0 through the pseudo-differentiator s·g/(s + g) discretized exactly
// (PseudoDifferentiator, as PaperController's θ̈_d), not the raw backward difference: a ramp
// θ̇0 = θ̇0(0) + c·t from rest is differentiated as c (1 − a^k) at sample k, a = e^{−g Ts}, and
// a step δ of θ̇0 as a kick δ (1 − a)/Ts decaying as a^k (the raw difference: δ/Ts, then 0).
TEST(ArmCogController, WithoutTheObserverTheBodyAccelerationIsPseudoDifferentiated) {
  const RobotModel model;
  const Vector5 q = posture(), dq0 = motion();
  const Vector2 command = model.arm_cog(q);
  for (double cutoff : {30.0, 100.0, 1000.0}) {
    ArmCogGains gains = plain_gains();
    gains.body_acceleration_cutoff = cutoff;
    const double a = std::exp(-cutoff * kTs);
    ArmCogController ramp(gains, kWeights, kTs, q.tail<3>());
    ramp.reset(model, q, dq0);
    EXPECT_EQ(ramp.body_acceleration(), 0.0);
    const double slope = 3.0;  // rad/s²
    Vector5 dq = dq0;
    for (int k = 1; k <= 200; ++k) {
      dq[kBody] = dq0[kBody] + slope * k * kTs;
      ramp.update(model, q, dq, command, Vector2::Zero());
      const double expected = slope * (1.0 - std::pow(a, k));
      ASSERT_NEAR(ramp.body_acceleration(), expected, 1e-9 * slope) << cutoff << " " << k;
    }
    ArmCogController step(gains, kWeights, kTs, q.tail<3>());
    step.reset(model, q, dq0);
    dq = dq0;
    dq[kBody] += 2e-3;  // rad/s: a gyro's noise-sized jump
    for (int k = 1; k <= 50; ++k) {
      step.update(model, q, dq, command, Vector2::Zero());
      const double expected = 2e-3 * (1.0 - a) / kTs * std::pow(a, k - 1);
      ASSERT_NEAR(step.body_acceleration(), expected, 1e-12) << cutoff << " " << k;
    }
  }
  // The default cut-off is PaperControllerConfig's differentiator_cutoff.
  EXPECT_EQ(ArmCogGains{}.body_acceleration_cutoff, 100.0);
}

// The joint map is the minimum-W-norm solution: q̈ = W⁻¹ J_aᵀ λ for some λ (no component
// W-orthogonal to the task's row space), and J_a q̈ = ẍ'.
TEST(ArmCogController, TheJointMapIsTheWeightedMinimumNormSolution) {
  const RobotModel model;
  const Vector5 q = posture();
  ArmCogController arm(plain_gains(), kWeights, kTs, q.tail<3>());
  arm.reset(model, q, Vector5::Zero());
  const Vector3 ddq = arm.update(model, q, Vector5::Zero(),
                                 model.arm_cog(q) + Vector2(0.005, 0.002), Vector2::Zero());
  const Eigen::Matrix<double, 2, 3> j = arm_columns(model, q);
  // W q̈ lies in the row space of J_a: its component along J_a's null vector n vanishes.
  const Vector3 null_vector = j.row(0).transpose().cross(j.row(1).transpose()).normalized();
  EXPECT_NEAR(null_vector.dot(kWeights.asDiagonal() * ddq), 0.0, 1e-10 * ddq.norm());
  EXPECT_LT((j * ddq - 400.0 * Vector2(0.005, 0.002)).norm(), 1e-10);
}

// (36): the null-space term k_v (q̇_cmd − q̇) + k_p (q_cmd − q) (q̇_cmd = 0), added as it is
// without the projector, and projected with (I − J⁺J) so the task does not see it.
TEST(ArmCogController, NullSpaceTermIsEq36ProjectedOrNot) {
  const RobotModel model;
  const Vector5 q = posture(), dq = motion();
  const Vector3 posture_command(0.9, -1.2, 0.4);
  ArmCogGains gains = plain_gains();
  gains.null_damping = 10.0;
  gains.null_stiffness = 25.0;
  const Vector2 command = model.arm_cog(q) + Vector2(0.01, 0.0);

  ArmCogGains no_null = gains;
  no_null.null_damping = 0.0;
  no_null.null_stiffness = 0.0;
  ArmCogController task_only(no_null, kWeights, kTs, posture_command);
  task_only.reset(model, q, dq);
  const Vector3 task = task_only.update(model, q, dq, command, Vector2::Zero());

  const Vector3 null_motion = 10.0 * (-dq.tail<3>()) + 25.0 * (posture_command - q.tail<3>());
  gains.project_null_space = false;
  ArmCogController unprojected(gains, kWeights, kTs, posture_command);
  unprojected.reset(model, q, dq);
  EXPECT_LT(
      (unprojected.update(model, q, dq, command, Vector2::Zero()) - (task + null_motion)).norm(),
      1e-12 * null_motion.norm());

  gains.project_null_space = true;
  ArmCogController projected(gains, kWeights, kTs, posture_command);
  projected.reset(model, q, dq);
  const Vector3 ddq = projected.update(model, q, dq, command, Vector2::Zero());
  const Eigen::Matrix<double, 2, 3> j = arm_columns(model, q);
  EXPECT_LT((j * (ddq - task)).norm(), 1e-10 * null_motion.norm());  // invisible to the task
  EXPECT_GT((ddq - task).norm(), 0.1 * null_motion.norm());          // but there
}

// With the observer, the reference is ẍ' = ẍ_ref + ẍ_err, ẍ_err = g_w/(s+g_w)(ẍ'_prev − ẍ).
// A robot that does not move (ẍ = 0) under a constant error e: ẍ_err[1] = 0 (nothing applied
// before), then ẍ_err[k] = a ẍ_err[k−1] + (1 − a)(K e + ẍ_err[k−1]) = ẍ_err[k−1] + (1 − a) K e,
// a = e^{−g_w Ts}: the observer integrates the shortfall, ẍ'[k] = K e (1 + (k − 1)(1 − a)).
TEST(ArmCogController, WorkspaceObserverIntegratesAShortfallOfTheReference) {
  const RobotModel model;
  const Vector5 q = posture();
  ArmCogGains gains = plain_gains();
  gains.use_workspace_observer = true;
  gains.workspace_gain = 60.0;
  ArmCogController arm(gains, kWeights, kTs, q.tail<3>());
  arm.reset(model, q, Vector5::Zero());
  const Vector2 error(0.004, -0.002);
  const double a = std::exp(-60.0 * kTs);
  const Eigen::Matrix<double, 2, 3> j = arm_columns(model, q);
  for (int k = 1; k <= 50; ++k) {
    const Vector3 ddq =
        arm.update(model, q, Vector5::Zero(), model.arm_cog(q) + error, Vector2::Zero());
    const Vector2 expected = 400.0 * error * (1.0 + (k - 1) * (1.0 - a));
    ASSERT_LT((arm.workspace_reference() - expected).norm(), 1e-12 * expected.norm())
        << "sample " << k;
    ASSERT_LT((j * ddq - expected).norm(), 1e-10 * expected.norm()) << "sample " << k;
  }
}

TEST(WeightedPseudoInverse, IsTheCorrectedEq33AndRefusesARankDeficientJacobian) {
  Eigen::Matrix<double, 2, 3> j;
  j << 0.3, -0.1, 0.2, 0.05, 0.4, -0.25;
  const Eigen::Matrix<double, 3, 2> pinv = weighted_pseudo_inverse(j, kWeights);
  const Eigen::Matrix3d w_inverse = kWeights.cwiseInverse().asDiagonal();
  const Eigen::Matrix<double, 3, 2> expected =
      w_inverse * j.transpose() * (j * w_inverse * j.transpose()).inverse();
  EXPECT_LT((pinv - expected).norm(), 1e-13 * expected.norm());
  EXPECT_LT((j * pinv - Eigen::Matrix2d::Identity()).norm(), 1e-14);

  EXPECT_INVALID_ARGUMENT(weighted_pseudo_inverse(Eigen::Matrix<double, 2, 3>::Zero(), kWeights),
                          "jacobian must have rank 2 (J W^-1 J^T invertible), got a singular "
                          "one: J W^-1 J^T has no finite inverse");
  j(1, 2) = kNan;
  EXPECT_INVALID_ARGUMENT(weighted_pseudo_inverse(j, kWeights),
                          "jacobian must be finite, got nan at index 5");
  j(1, 2) = 0.0;
  EXPECT_INVALID_ARGUMENT(weighted_pseudo_inverse(j, Vector3(1.0, 1.0, 0.0)),
                          "weights must all be > 0, got 0 at index 2");
}

TEST(ArmCogController, RejectsBadArgumentsNamingThemAndTheirValues) {
  const Vector3 posture_command = posture().tail<3>();
  EXPECT_INVALID_ARGUMENT(
      ArmCogController(ArmCogGains{}, Vector3(0.15, -0.1, 0.06), kTs, posture_command),
      "weights must all be > 0, got -0.1 at index 1");
  EXPECT_INVALID_ARGUMENT(
      ArmCogController(ArmCogGains{}, Vector3(0.15, kNan, 0.06), kTs, posture_command),
      "weights must be finite, got nan at index 1");
  EXPECT_INVALID_ARGUMENT(ArmCogController(ArmCogGains{}, kWeights, kTs, Vector3(0.8, kInf, 0.6)),
                          "posture_command must be finite, got inf at index 1");
  EXPECT_INVALID_ARGUMENT(ArmCogController(ArmCogGains{}, kWeights, 0.0, posture_command),
                          "sample_time must be a finite number > 0, got 0");
  ArmCogGains gains;
  gains.khp = -1.0;
  EXPECT_INVALID_ARGUMENT(ArmCogController(gains, kWeights, kTs, posture_command),
                          "khp must be a finite number >= 0, got -1");
  gains = ArmCogGains{};
  gains.workspace_gain = 600.0;  // g_w·Ts = 0.6: the observer's range is named by the gain
  EXPECT_INVALID_ARGUMENT(ArmCogController(gains, kWeights, kTs, posture_command),
                          "workspace_gain * sample_time must be <= 0.5 (workspace_gain = 600 "
                          "rad/s, sample_time = 0.001 s), got 0.6");
  gains = ArmCogGains{};
  gains.body_acceleration_cutoff = M_PI / kTs;  // at the Nyquist rate
  EXPECT_INVALID_ARGUMENT(ArmCogController(gains, kWeights, kTs, posture_command),
                          "body_acceleration_cutoff must be below the Nyquist rate pi / "
                          "sample_time = 3141.592653589793 rad/s (sample_time = 0.001 s), got "
                          "3141.592653589793 rad/s");
  gains.body_acceleration_cutoff = 0.0;
  EXPECT_INVALID_ARGUMENT(ArmCogController(gains, kWeights, kTs, posture_command),
                          "body_acceleration_cutoff must be a finite number > 0, got 0");

  const RobotModel model;
  const Vector5 q = posture();
  ArmCogController arm(ArmCogGains{}, kWeights, kTs, posture_command);
  Vector5 bad = Vector5::Zero();
  bad[3] = kNan;
  EXPECT_INVALID_ARGUMENT(arm.reset(model, q, bad), "dq must be finite, got nan at index 3");
  arm.reset(model, q, Vector5::Zero());
  EXPECT_INVALID_ARGUMENT(arm.update(model, q, bad, Vector2::Zero(), Vector2::Zero()),
                          "dq must be finite, got nan at index 3");
  EXPECT_INVALID_ARGUMENT(
      arm.update(model, q, Vector5::Zero(), Vector2(kInf, 0.0), Vector2::Zero()),
      "cog_command must be finite, got inf at index 0");
  EXPECT_INVALID_ARGUMENT(
      arm.update(model, q, Vector5::Zero(), Vector2::Zero(), Vector2(0.0, kNan)),
      "cog_velocity_command must be finite, got nan at index 1");
  EXPECT_INVALID_ARGUMENT(arm.update(model, bad, Vector5::Zero(), Vector2::Zero(), Vector2::Zero()),
                          "q must be finite, got nan at index 3");
}

}  // namespace
}  // namespace twowheel
