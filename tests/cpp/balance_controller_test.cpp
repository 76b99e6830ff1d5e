// The balance law (15), its command integration (18)–(19) and the corrected (16)–(17) it is
// designed by, against their closed forms; and the argument checks.

#include "twowheel/control/balance_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "expect_invalid_argument.hpp"
#include "twowheel/model/robot_model.hpp"

namespace twowheel {
namespace {

constexpr double kR = 0.2, kL0 = 0.125, kG = 9.81, kTs = 1e-3;  // Table 6, Ts
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(BalanceController, UpdateIsEq15) {
  BalanceController balance(BalanceGains{100.0, 10.0}, kTs);
  balance.reset(0.0, 0.0);
  const double a = balance.update(0.03, -0.2, 0.01, 0.05, 0.7);
  EXPECT_DOUBLE_EQ(a, 100.0 * (0.03 - 0.01) + 10.0 * (-0.2 - 0.05) - 0.7);
  EXPECT_EQ(balance.acceleration_command(), a);
}

// The commanded wheel angle and rate are the exact integral of the acceleration held from each
// update to the next. reset() starts the command one sample before the first update: that
// update advances the angle by Ts·ω (no acceleration held yet). After n more samples of a
// constant A: ω + n Ts A and θ + ω (n + 1) Ts + ½ A (n Ts)².
TEST(BalanceController, CommandIsTheExactIntegralOfTheHeldAcceleration) {
  BalanceController balance(BalanceGains{50.0, 4.0}, kTs);
  const double angle = 1.5, rate = -0.4;
  balance.reset(angle, rate);
  EXPECT_EQ(balance.angle_command(), angle);
  EXPECT_EQ(balance.rate_command(), rate);
  EXPECT_EQ(balance.acceleration_command(), 0.0);
  const double held = balance.update(0.02, 0.1, 0.0, 0.0, 0.0);  // held from here on
  EXPECT_DOUBLE_EQ(balance.angle_command(), angle + rate * kTs);
  EXPECT_EQ(balance.rate_command(), rate);
  for (int n = 1; n <= 1000; ++n) {
    balance.update(0.02, 0.1, 0.0, 0.0, 0.0);
    const double t = n * kTs;
    ASSERT_NEAR(balance.rate_command(), rate + held * t, 1e-12) << "sample " << n;
    ASSERT_NEAR(balance.angle_command(), angle + rate * (t + kTs) + 0.5 * held * t * t, 1e-12)
        << "sample " << n;
  }
}

// A varying acceleration: each interval adds Ts·ω_k + ½ Ts² a_k, ω_{k+1} = ω_k + Ts a_k.
TEST(BalanceController, EachIntervalIntegratesThePreviousAcceleration) {
  BalanceController balance(BalanceGains{80.0, 6.0}, kTs);
  balance.reset(0.0, 0.0);
  double angle = 0.0, rate = 0.0, previous = 0.0;
  for (int k = 0; k < 300; ++k) {
    const double body = 0.05 * std::sin(0.02 * k),
                 body_rate = 0.05 * 0.02 / kTs * std::cos(0.02 * k);
    angle += kTs * rate + 0.5 * kTs * kTs * previous;
    rate += kTs * previous;
    previous = balance.update(body, body_rate, 0.0, 0.0, 0.0);
    ASSERT_DOUBLE_EQ(balance.angle_command(), angle);
    ASSERT_DOUBLE_EQ(balance.rate_command(), rate);
  }
}

TEST(BalanceGains, FromResponseIsTheCorrectedEq17AndItsInverse) {
  const double omega = 7.0, zeta = 0.8;
  const BalanceGains gains = BalanceGains::from_response(omega, zeta, kR, kL0, kG);
  EXPECT_DOUBLE_EQ(gains.kpd, (kL0 * omega * omega + kG) / kR);
  EXPECT_DOUBLE_EQ(gains.kvd, 2.0 * zeta * omega * kL0 / kR);
  EXPECT_NEAR(gains.natural_frequency_squared(kR, kL0, kG), omega * omega, 1e-12);
  EXPECT_NEAR(gains.damping_ratio(kR, kL0, kG), zeta, 1e-14);
}

// Table 7's printed gains: R Kpd = 2.1 < g, so the corrected ωn² is negative and ζ undefined.
// The paper's own (17) gives them ωn = √((R Kpd + g)/l0) ≈ 9.76 rad/s, ζ ≈ 2.23.
TEST(BalanceGains, PrintedGainsAndTheDesignsBuiltFromThem) {
  const BalanceGains printed = BalanceGains::paper_printed();
  EXPECT_EQ(printed.kpd, 10.5);
  EXPECT_EQ(printed.kvd, 27.2);
  EXPECT_DOUBLE_EQ(printed.natural_frequency_squared(kR, kL0, kG), (kR * 10.5 - kG) / kL0);
  EXPECT_LT(printed.natural_frequency_squared(kR, kL0, kG), 0.0);
  EXPECT_TRUE(std::isnan(printed.damping_ratio(kR, kL0, kG)));

  const double omega = std::sqrt((kR * 10.5 + kG) / kL0);
  EXPECT_NEAR(omega, 9.7611, 1e-4);
  const BalanceGains response = BalanceGains::paper_response(kR, kL0, kG);
  EXPECT_NEAR(std::sqrt(response.natural_frequency_squared(kR, kL0, kG)), omega, 1e-12);
  EXPECT_NEAR(response.kvd, 27.2, 1e-12);  // the printed Kvd, realized with the same ωn
  EXPECT_NEAR(response.damping_ratio(kR, kL0, kG), 27.2 * kR / (2.0 * kL0 * omega), 1e-12);
  EXPECT_NEAR(response.kpd, 108.6, 1e-9);

  const BalanceGains design = BalanceGains::default_design(kR, kL0, kG);
  EXPECT_NEAR(design.kpd, 108.6, 1e-9);
  EXPECT_NEAR(design.kvd, 2.0 * omega * kL0 / kR, 1e-12);
  EXPECT_NEAR(design.damping_ratio(kR, kL0, kG), 1.0, 1e-12);
}

// (15) on the linearized, corrected (13) with ideal wheel acceleration, θ̈0 = (g θ0 − R θ̈w)/l0,
// is the critically damped s² + 2ωn s + ωn² of the default design: from θ0(0) at rest,
// θ0(t) = θ0(0) (1 + ωn t) e^{−ωn t}. The controller holds its output over each sample, so the
// sampled loop deviates by O(ωn Ts): the deviation halves with Ts.
double worst_deviation_from_the_critically_damped_response(double ts) {
  const BalanceGains gains = BalanceGains::default_design(kR, kL0, kG);
  const double omega = std::sqrt(gains.natural_frequency_squared(kR, kL0, kG));
  BalanceController balance(gains, ts);
  balance.reset(0.0, 0.0);
  const double start = 0.05;
  double angle = start, rate = 0.0, worst = 0.0;
  // Between samples θ̈0 = (g θ0 − R u)/l0 with u held: solved exactly by the hyperbolic
  // functions of λ = √(g/l0) about the equilibrium θ* = R u / g.
  const double lambda = std::sqrt(kG / kL0);
  const int samples = static_cast<int>(std::lround(1.0 / ts));
  for (int k = 0; k < samples; ++k) {
    const double t = k * ts;
    worst = std::max(worst, std::abs(angle - start * (1.0 + omega * t) * std::exp(-omega * t)));
    const double u = balance.update(angle, rate, 0.0, 0.0, 0.0);
    const double equilibrium = kR * u / kG, offset = angle - equilibrium;
    const double c = std::cosh(lambda * ts), s = std::sinh(lambda * ts);
    angle = equilibrium + offset * c + rate / lambda * s;
    rate = offset * lambda * s + rate * c;
  }
  return worst / start;
}

TEST(BalanceGains, ClosedLoopOnTheCorrectedEq13IsTheDesignedSecondOrderResponse) {
  const double coarse = worst_deviation_from_the_critically_damped_response(2e-3);
  const double fine = worst_deviation_from_the_critically_damped_response(1e-3);
  const double finer = worst_deviation_from_the_critically_damped_response(5e-4);
  std::printf("worst |θ0 − closed form| / θ0(0): %.3g (Ts 2 ms), %.3g (1 ms), %.3g (0.5 ms)\n",
              coarse, fine, finer);
  EXPECT_LT(fine, 0.01);                 // ωn Ts ≈ 0.01
  EXPECT_NEAR(coarse / fine, 2.0, 0.1);  // first order in Ts: the hold, nothing else
  EXPECT_NEAR(fine / finer, 2.0, 0.1);
}

// for_robot: on the full model's θ0 row with the arm held and the wheel's travel imposed,
// (M11 − M10) θ̈0 = k θ0 − M10 θ̈w, so the gains give ωn² = (M10 Kpd − k)/(M11 − M10) and
// 2 ζ ωn = M10 Kvd/(M11 − M10). k is taken here from the potential energy's curvature
// (−∂²U/∂θ0²), independently of the gravity vector the design differentiates.
TEST(BalanceGains, ForRobotPlacesThePolesOfTheFullModelsBodyEquation) {
  const RobotModel model;
  Vector5 posture;
  posture << 0.3, 0.04, 0.8, -1.4, 0.6;
  const double omega = 8.0, zeta = 0.9;
  const BalanceGains gains = BalanceGains::for_robot(model, posture, omega, zeta);
  Vector5 upright = posture;
  upright[kBody] = 0.0;
  const Matrix5 m = model.mass_matrix(upright);
  const double h = 1e-4;
  Vector5 plus = upright, minus = upright;
  plus[kBody] = h;
  minus[kBody] = -h;
  const double curvature = (model.potential_energy(plus) - 2.0 * model.potential_energy(upright) +
                            model.potential_energy(minus)) /
                           (h * h);
  const double stiffness = -curvature;
  EXPECT_GT(stiffness, 0.0);  // upright is unstable
  const double inertia = m(kBody, kBody) - m(kBody, kWheel), coupling = m(kBody, kWheel);
  const double omega_squared = (coupling * gains.kpd - stiffness) / inertia;
  EXPECT_NEAR(std::sqrt(omega_squared), omega, 1e-5 * omega);
  EXPECT_NEAR(coupling * gains.kvd / inertia / (2.0 * std::sqrt(omega_squared)), zeta, 1e-5);
}

TEST(BalanceController, RejectsBadArgumentsNamingThemAndTheirValues) {
  EXPECT_INVALID_ARGUMENT(BalanceController(BalanceGains{100.0, 10.0}, 0.0),
                          "sample_time must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(BalanceController(BalanceGains{100.0, 10.0}, kNan),
                          "sample_time must be a finite number > 0, got nan");
  EXPECT_INVALID_ARGUMENT(BalanceController(BalanceGains{kNan, 10.0}, kTs),
                          "kpd must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(BalanceController(BalanceGains{100.0, -kInf}, kTs),
                          "kvd must be finite, got -inf");

  BalanceController balance(BalanceGains{100.0, 10.0}, kTs);
  balance.reset(0.1, 0.2);
  EXPECT_INVALID_ARGUMENT(balance.update(kNan, 0, 0, 0, 0), "body_angle must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(balance.update(0, kInf, 0, 0, 0), "body_rate must be finite, got inf");
  EXPECT_INVALID_ARGUMENT(balance.update(0, 0, -kInf, 0, 0),
                          "angle_command must be finite, got -inf");
  EXPECT_INVALID_ARGUMENT(balance.update(0, 0, 0, kNan, 0), "rate_command must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(balance.update(0, 0, 0, 0, kNan), "interaction must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(balance.reset(kNan, 0), "wheel_angle must be finite, got nan");
  EXPECT_INVALID_ARGUMENT(balance.reset(0, kInf), "wheel_rate must be finite, got inf");
  // A refused call leaves the state as it was.
  EXPECT_EQ(balance.angle_command(), 0.1);
  EXPECT_EQ(balance.rate_command(), 0.2);
  EXPECT_EQ(balance.acceleration_command(), 0.0);

  EXPECT_INVALID_ARGUMENT(BalanceGains::from_response(0.0, 1.0, kR, kL0, kG),
                          "natural_frequency must be a finite number > 0, got 0");
  EXPECT_INVALID_ARGUMENT(BalanceGains::from_response(5.0, 1.0, -kR, kL0, kG),
                          "wheel_radius must be a finite number > 0, got -0.2");
  EXPECT_INVALID_ARGUMENT(BalanceGains::for_robot(RobotModel(), Vector5::Zero(), 5.0, kNan),
                          "damping_ratio must be a finite number > 0, got nan");
}

}  // namespace
}  // namespace twowheel
