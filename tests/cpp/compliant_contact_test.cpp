// The compliant contact: its law (an enveloping tyre: springs over the contact length, their
// Hunt–Crossley damping, regularized Coulomb friction, springs in series, rounded edges), the plant
// it drives (energy, slip), hops and bad input.

#include "twowheel/terrain/compliant_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "twowheel/model/robot_model.hpp"
#include "twowheel/simulation/compliant_plant.hpp"
#include "twowheel/simulation/simulator.hpp"

namespace twowheel {
namespace {

constexpr double kR = 0.2;

double series(double a, double b) { return a * b / (a + b); }

template <class F>
std::string message_of(F&& call) {
  try {
    call();
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return "(no exception)";
}

// The closed form of a flat patch: a rim of radius R pressed δ into a level floor dips under it
// over |u| <= a = √(R² − (R − δ)²), the local deflection δ(u) = √(R² − u²) − (R − δ), and the
// springs carry F_z = k ∫ δ(u) du = k (R² asin(a/R) − a (R − δ)).
double flat_patch_load(double k, double depth) {
  const double a = std::sqrt(kR * kR - (kR - depth) * (kR - depth));
  return k * (kR * kR * std::asin(a / kR) - a * (kR - depth));
}

// ∫ ½ k δ(u)² du by the composite Simpson rule on 20000 intervals (an independent quadrature).
double flat_patch_energy(double k, double depth) {
  const double a = std::sqrt(kR * kR - (kR - depth) * (kR - depth));
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double u = -a + 2.0 * a * i / n;
    const double d = std::max(0.0, std::sqrt(kR * kR - u * u) - (kR - depth));
    sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * 0.5 * k * d * d;
  }
  return sum * 2.0 * a / n / 3.0;
}

TEST(CompliantContact, AFlatPatchCarriesTheIntegralOfItsSpringsAndNeverPulls) {
  ContactParams p;
  const CompliantContact contact(FloorProfile(), p, kR);
  const double k = series(p.tyre_stiffness, p.floor_stiffness);
  const double alpha = (p.tyre_damping / p.tyre_stiffness + p.floor_damping / p.floor_stiffness) /
                       (1.0 / p.tyre_stiffness + 1.0 / p.floor_stiffness);
  EXPECT_DOUBLE_EQ(contact.stiffness(-1), k);
  for (double depth : {1e-5, 0.001, 0.003, 0.01}) {
    const ContactForces at_rest = contact.forces(Vector2(0.4, kR - depth), Vector2::Zero(), 0.0);
    ASSERT_EQ(at_rest.contacts, 1);
    EXPECT_NEAR(at_rest.force.y(), flat_patch_load(k, depth), 1e-10 * flat_patch_load(k, depth));
    EXPECT_NEAR(at_rest.force.x(), 0.0, 1e-9 * at_rest.force.y());  // symmetric about the axle
    // The deepest quadrature node, the nearest to u = 0 (at 0.18 of the half-length a).
    EXPECT_LT(at_rest.penetration, depth);
    EXPECT_GT(at_rest.penetration, 0.95 * depth);  // δ (1 − 0.18²) at most below
    EXPECT_NEAR(at_rest.elastic_energy, flat_patch_energy(k, depth),
                1e-6 * flat_patch_energy(k, depth));
  }
  const double depth = 0.003;
  // Pressed down at 0.4 m/s: every spring's rate is 0.4 m/s (without friction, which a rim
  // pressed in slides against, its points moving along their tangents).
  ContactParams frictionless = p;
  frictionless.friction_coefficient = 0.0;
  const CompliantContact contact_without_friction(FloorProfile(), frictionless, kR);
  const ContactForces pressing =
      contact_without_friction.forces(Vector2(0.4, kR - depth), Vector2(0.0, -0.4), 0.0);
  EXPECT_NEAR(pressing.force.y(), flat_patch_load(k, depth) * (1.0 + alpha * 0.4),
              1e-9 * pressing.force.y());
  // Leaving faster than 1/α: the damping term would pull, the force is zero instead.
  const ContactForces leaving =
      contact.forces(Vector2(0.4, kR - depth), Vector2(0.0, 2.0 / alpha), 0.0);
  EXPECT_EQ(leaving.normal_force, 0.0);
  EXPECT_EQ(leaving.force.norm(), 0.0);
  const ContactForces in_air = contact.forces(Vector2(0.4, kR + 1e-6), Vector2::Zero(), 0.0);
  EXPECT_EQ(in_air.contacts, 0);
  EXPECT_EQ(in_air.force.norm(), 0.0);
}

// The static deflection under the robot's weight: the depth at which the closed form carries it
// (found here by the closed form's own bisection) is where resting_height puts the axle.
TEST(CompliantContact, TheRestingHeightCarriesTheLoadAtTheClosedFormsDeflection) {
  ContactParams p;
  const CompliantContact contact(FloorProfile(), p, kR);
  const double k = series(p.tyre_stiffness, p.floor_stiffness);
  const double weight = RobotModel().total_mass() * 9.81;
  double low = 0.0, high = 0.05;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (low + high);
    (flat_patch_load(k, mid) < weight ? low : high) = mid;
  }
  const double z = contact.resting_height(0.3, weight);
  std::printf(
      "static deflection under %.1f N: %.4f mm (closed form %.4f mm), contact length %.1f mm\n",
      weight, (kR - z) * 1e3, low * 1e3, 2e3 * std::sqrt(kR * kR - (kR - low) * (kR - low)));
  EXPECT_NEAR(kR - z, low, 1e-10);
  EXPECT_NEAR(contact.forces(Vector2(0.3, z), Vector2::Zero(), 0.0).force.y(), weight,
              1e-6 * weight);
}

TEST(CompliantContact, FrictionOpposesTheSlipAndIsBoundedByMuTimesTheNormalForce) {
  ContactParams p;
  p.friction_coefficient = 0.6;
  const CompliantContact contact(FloorProfile(), p, kR);
  const Vector2 centre(0.0, kR - 0.002);
  for (double slip : {-3.0, -0.1, -0.01, 0.0, 0.01, 0.1, 3.0}) {
    // Slip = ċ·t − R φ̇ (the tread at the free radius): spin the wheel at rest, the same slip
    // at every point of the patch.
    const double wheel_rate = -slip / kR;
    const ContactForces f = contact.forces(centre, Vector2::Zero(), wheel_rate);
    EXPECT_NEAR(f.slip_velocity, slip, 1e-12);
    EXPECT_LE(f.tangential_force * slip, 0.0);
    EXPECT_LE(std::abs(f.tangential_force), p.friction_coefficient * f.normal_force * (1 + 1e-12));
    const double expected = -p.friction_coefficient * f.normal_force * slip /
                            std::sqrt(slip * slip + p.slip_velocity * p.slip_velocity);
    EXPECT_NEAR(f.tangential_force, expected, 1e-9);
    // A backward friction at the bottom turns the wheel forward: torque −R F_t.
    EXPECT_NEAR(f.axle_torque, -kR * f.tangential_force, 1e-9);
    // Horizontal: each point's tangent is tilted by its angle ψ (|ψ| < 0.15 rad here).
    EXPECT_NEAR(f.force.x(), f.tangential_force, 0.01 * std::abs(f.tangential_force) + 1e-12);
  }
}

// Every spring pushes radially, through the axle: without friction the contact has no torque
// about the axle. At a small step's sharp edge, touched only there (the wheel lifted clear of the
// lower floor), the force points along the line from the corner to the axle, as a rigid edge's
// would; pressed onto both, the edge's share pushes back and the floor's up.
TEST(CompliantContact, ASmallEdgesForceActsThroughTheAxle) {
  FloorProfile floor;
  floor.add_step(1.0, 0.001);
  ContactParams p;
  p.tyre_damping = p.floor_damping = 0.0;
  p.friction_coefficient = 0.0;
  const CompliantContact contact(floor, p, kR);
  const Vector2 corner(1.0, 0.001);
  // The rim dips 1e-6 m under the corner's height at the corner, the axle 1.5 cm before it.
  const double u = -0.015;
  const Vector2 centre(corner.x() + u, corner.y() - 1e-6 + std::sqrt(kR * kR - u * u));
  ASSERT_GT(centre.y() - kR, 0.0);  // clear of the lower floor
  const ContactForces f = contact.forces(centre, Vector2::Zero(), 0.0);
  ASSERT_EQ(f.contacts, 1);
  const Vector2 towards_axle = (centre - corner).normalized();
  std::printf("edge alone: force (%.4g, %.4g) N, %.2e rad from the corner-axle line\n", f.force.x(),
              f.force.y(), std::acos(f.force.normalized().dot(towards_axle)));
  EXPECT_LT(std::acos(std::min(1.0, f.force.normalized().dot(towards_axle))), 1e-3);
  EXPECT_LT(f.force.x(), 0.0);
  EXPECT_EQ(f.axle_torque, 0.0);
  // Pressed 2 mm into the lower floor at the same x: the step's 1 mm loads the springs past the
  // edge, the total still through the axle, pushing back less than the edge alone would tilt it.
  const Vector2 pressed(centre.x(), kR - 0.002);
  const ContactForces both = contact.forces(pressed, Vector2::Zero(), 0.0);
  EXPECT_EQ(both.contacts, 2);
  EXPECT_EQ(both.axle_torque, 0.0);
  EXPECT_LT(both.force.x(), 0.0);
  const double tilt = std::atan2(-both.force.x(), both.force.y());
  EXPECT_GT(tilt, 0.0);
  EXPECT_LT(tilt, std::atan2(-towards_axle.x(), towards_axle.y()));
}

// A rounded edge (edge_radius r): the surface is the arc of radius r about (x_e + r, h − r).
// Touched at 10° from the vertical only there, the force is along the arc's normal there.
TEST(CompliantContact, ARoundedEdgeIsTheArcOfItsRadius) {
  FloorFeature step;
  step.kind = FloorFeature::Kind::kStep;
  step.start = 1.0;
  step.height = 0.01;
  step.edge_radius = 0.004;
  FloorProfile floor;
  floor.add(step);
  const CompliantContact contact(floor, ContactParams{}, kR);
  const Vector2 arc_centre(1.0 + 0.004, 0.01 - 0.004);
  const double tilt = 10.0 * M_PI / 180.0;
  const Vector2 direction(-std::sin(tilt), std::cos(tilt));
  const Vector2 centre = arc_centre + (0.004 + kR - 1e-6) * direction;
  const ContactForces f = contact.forces(centre, Vector2::Zero(), 0.0);
  ASSERT_EQ(f.contacts, 1);
  EXPECT_LT(std::acos(std::min(1.0, f.force.normalized().dot(direction))), 1e-3);
  EXPECT_LT((f.point - (arc_centre + 0.004 * direction)).norm(), 1e-4);
}

// A carpet: a step up with its own material and a step down back to the floor's.
TEST(CompliantContact, AFeaturesMaterialHoldsFromItsStartToTheNextFeature) {
  FloorFeature up;
  up.kind = FloorFeature::Kind::kStep;
  up.start = 1.0;
  up.height = 0.005;
  up.stiffness = 2e5;
  up.damping = 2.0;
  FloorFeature down = up;
  down.start = 2.0;
  down.height = -0.005;
  down.stiffness = down.damping = std::nan("");
  FloorProfile floor;
  floor.add(up).add(down);
  ContactParams p;
  p.floor_stiffness = 1e9;
  const CompliantContact contact(floor, p, kR);
  const ContactForces on_floor = contact.forces(Vector2(0.5, kR - 0.001), Vector2::Zero(), 0.0);
  const ContactForces on_carpet =
      contact.forces(Vector2(1.5, 0.005 + kR - 0.001), Vector2::Zero(), 0.0);
  const ContactForces after = contact.forces(Vector2(2.5, kR - 0.001), Vector2::Zero(), 0.0);
  const double floor_load = flat_patch_load(series(p.tyre_stiffness, 1e9), 0.001);
  EXPECT_NEAR(on_floor.force.y(), floor_load, 1e-9 * floor_load);
  EXPECT_NEAR(on_carpet.force.y(), flat_patch_load(series(p.tyre_stiffness, 2e5), 0.001),
              1e-9 * floor_load);
  EXPECT_NEAR(after.force.y(), on_floor.force.y(), 1e-9 * floor_load);
}

// --- the plant ---

using State = CompliantPlant::State;

State rk4(const CompliantPlant& plant, const State& x, double h, const Vector7& applied) {
  const State k1 = plant.rate(x, applied), k2 = plant.rate(x + 0.5 * h * k1, applied);
  const State k3 = plant.rate(x + 0.5 * h * k2, applied), k4 = plant.rate(x + h * k3, applied);
  return x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// No control, friction-free joints, no damping: rolling at 2 m/s for 0.3 s over a 1 cm step (edge
// rounded to 2 mm), the robot's energy (kinetic + gravity + the contact's elastic) never rises
// above its start; friction only takes energy. The tolerance is the integration's: measured 2e-7 J
// at the 0.1 ms step used here (1e-5 J bound, against 67 J of kinetic energy and a 1 J contact
// store).
TEST(CompliantPlant, APassiveCrossingCreatesNoEnergy) {
  const RobotModel model;
  FloorFeature step;
  step.kind = FloorFeature::Kind::kStep;
  step.start = 0.2;
  step.height = 0.01;
  step.edge_radius = 0.002;
  FloorProfile floor;
  floor.add(step);
  ContactParams p;
  p.tyre_damping = p.floor_damping = 0.0;
  const CompliantPlant plant(model, floor, p);
  Vector5 q, dq;
  q << 0.0, 0.0, 0.8, -1.4, 0.6;
  dq << 2.0 / kR, 0.0, 0.0, 0.0, 0.0;
  State x = plant.initial_state(q, dq);
  const auto energy = [&](const State& at) {
    return plant.mechanical_energy(at) + plant.contact_energy(at);
  };
  const double e0 = energy(x);
  double rise = -1e300;
  const double h = 1e-4;
  for (int i = 0; i < 3000; ++i) {
    x = rk4(plant, x, h, Vector7::Zero());
    rise = std::max(rise, energy(x) - e0);
  }
  std::printf(
      "passive crossing: largest rise of the energy %.3g J, final change %.3g J, x = %.3f m\n",
      rise, energy(x) - e0, x[kFreeX]);
  EXPECT_GT(x[kFreeX], 0.35);  // over the step
  EXPECT_GT(x[kFreeZ], kR);    // on top of it
  EXPECT_LT(rise, 1e-5);
}

// The same crossing without friction (μ = 0) and without damping conserves the energy: the
// normal force is the gradient of ∫ ½ k δ² dξ. The drift is RK4's: 1.96e-7 J of 128 J at
// 0.1 ms (bound 5e-7 J), shrinking 2.2x when the step halves (9.05e-8 J at 0.05 ms): about first
// order, not RK4's fourth, because the force is only C¹ in the state where a stretch of contact
// begins (at the edge's first touch the load grows as the rim's dip to the power 3/2).
TEST(CompliantPlant, AFrictionlessElasticCrossingConservesTheEnergy) {
  const RobotModel model;
  FloorFeature step;
  step.kind = FloorFeature::Kind::kStep;
  step.start = 0.2;
  step.height = 0.01;
  step.edge_radius = 0.002;
  FloorProfile floor;
  floor.add(step);
  ContactParams p;
  p.tyre_damping = p.floor_damping = 0.0;
  p.friction_coefficient = 0.0;
  const CompliantPlant plant(model, floor, p);
  Vector5 q, dq;
  q << 0.0, 0.0, 0.8, -1.4, 0.6;
  dq << 2.0 / kR, 0.0, 0.0, 0.0, 0.0;
  const auto energy = [&](const State& at) {
    return plant.mechanical_energy(at) + plant.contact_energy(at);
  };
  double drifts[2];
  for (int halving = 0; halving < 2; ++halving) {
    const double h = 1e-4 / (1 << halving);
    State x = plant.initial_state(q, dq);
    const double e0 = energy(x);
    double drift = 0.0;
    for (int i = 0; i < 3000 * (1 << halving); ++i) {
      x = rk4(plant, x, h, Vector7::Zero());
      drift = std::max(drift, std::abs(energy(x) - e0));
    }
    std::printf("frictionless crossing at h = %g s: energy %.3f J, largest drift %.3g J\n", h, e0,
                drift);
    EXPECT_GT(x[kFreeX], 0.35);
    drifts[halving] = drift;
  }
  const double drift = drifts[0];
  EXPECT_GT(drifts[0], 1.5 * drifts[1]);
  EXPECT_LT(drift, 5e-7);
}

// An external torque of 20 N·m on the wheel from rest, 50 ms: traction near 65 N. On μ = 0.05
// (12 N at most) the wheel spins; on μ = 1 it rolls, slipping only the regularization's creep
// v_s·r/√(1 − r²), r = |F_t|/(μ F_n) (about 0.018 m/s here; stated bound 0.03 m/s, and within
// 5 % of the formula), against an axle speed near 0.4 m/s.
TEST(CompliantPlant, ASpunWheelSlipsOnALowFrictionFloorAndRollsOnAHighOne) {
  const RobotModel model;
  Vector5 q, dq;
  q << 0.0, 0.0, 0.8, -1.4, 0.6;
  dq.setZero();
  // On the wheel alone (on φ = θw + θ0: both rows), so that the uncontrolled body is not spun
  // by a motor's reaction.
  Vector7 applied = Vector7::Zero();
  applied[kFreeWheel] = 20.0;
  applied[kFreeBody] = 20.0;
  for (double mu : {0.05, 1.0}) {
    ContactParams p;
    p.friction_coefficient = mu;
    const FloorProfile level;  // the plant holds it by reference
    const CompliantPlant plant(model, level, p);
    State x = plant.initial_state(q, dq);
    for (int i = 0; i < 500; ++i) x = rk4(plant, x, 1e-4, applied);
    const double speed = x[kFreeCoordinates + kFreeX];
    const ContactForces f = plant.contact_forces(x);
    const double r = std::abs(f.tangential_force) / (mu * f.normal_force);
    const double creep = p.slip_velocity * r / std::sqrt(1.0 - r * r);
    std::printf("mu = %.2f: axle speed %.4f m/s, slip %.4f m/s (creep formula %.4f)\n", mu, speed,
                f.slip_velocity, creep);
    if (mu < 0.1) {
      EXPECT_LT(f.slip_velocity, -0.5);  // the tread runs backwards over the floor
    } else {
      EXPECT_GT(speed, 0.3);
      EXPECT_LT(std::abs(f.slip_velocity), 0.03);
      EXPECT_NEAR(std::abs(f.slip_velocity), creep, 0.05 * creep);
    }
  }
}

// --- the simulator's compliant mode ---

class ZeroCurrents : public Controller {
 public:
  std::unique_ptr<Controller> clone() const override {
    return std::make_unique<ZeroCurrents>(*this);
  }
  double sample_time() const override { return 1e-3; }
  void reset(const Measurement&) override {}
  Vector4 update(const Measurement&) override { return Vector4::Zero(); }
};

// Rolling off a 2 cm ledge at 2 m/s: the wheel flies about √(2h/g) = 64 ms and lands; the hop
// is logged and the run goes on. With an air-time limit shorter than the flight, the run ends
// with left_floor.
TEST(CompliantSimulation, AHopOffALedgeIsLoggedAndTheRunGoesOn) {
  PlantParams plant;
  FloorProfile floor;
  floor.add_step(0.3, -0.02);
  SimulationOptions options;
  options.duration = 0.5;
  options.fall_angle = 1.5;
  options.initial_q << 0.0, 0.0, 0.8, -1.4, 0.6;
  options.initial_dq << 2.0 / kR, 0.0, 0.0, 0.0, 0.0;
  options.contact.compliant = true;
  ZeroCurrents controller;
  const SimulationLog log = simulate(plant, controller, FreeFloor(), options, floor);
  ASSERT_FALSE(log.left_floor);
  EXPECT_EQ(log.samples(), 501);
  ASSERT_GE(log.hops.size(), 1u);
  const Hop& hop = log.hops.front();
  std::printf("hop at %.4f s: %.4f s in the air, landing impulse %.3f N·s (%zu hops)\n",
              hop.start_time, hop.air_time, hop.landing_impulse, log.hops.size());
  EXPECT_GT(hop.start_time, 0.1);
  EXPECT_GT(hop.air_time, 0.02);
  EXPECT_LT(hop.air_time, 0.1);
  EXPECT_GT(hop.landing_impulse, 0.0);
  EXPECT_LT(log.wheel_centre(500, 1), kR + 0.001 - 0.02);  // landed on the lower floor

  options.contact.air_time_limit = 0.01;
  ZeroCurrents again;
  const SimulationLog cut = simulate(plant, again, FreeFloor(), options, floor);
  EXPECT_TRUE(cut.left_floor);
  EXPECT_NEAR(cut.left_floor_time, hop.start_time + 0.01, 0.0015);
}

// On the level floor with no slip demanded the compliant run follows the rigid one: a
// balancing-free roll-out, x within 1 mm of R φ after 0.3 s.
TEST(CompliantSimulation, OnTheLevelFloorTheAxleFollowsTheRollingWheel) {
  PlantParams plant;
  SimulationOptions options;
  options.duration = 0.3;
  options.initial_q << 0.0, 0.0, 0.8, -1.4, 0.6;
  options.initial_dq << 0.5 / kR, 0.0, 0.0, 0.0, 0.0;
  options.contact.compliant = true;
  ZeroCurrents controller;
  const SimulationLog log = simulate(plant, controller, FreeFloor(), options);
  const Eigen::Index last = log.samples() - 1;
  const double rolled = kR * (log.q(last, kWheel) + log.q(last, kBody));
  EXPECT_NEAR(log.wheel_position[last], rolled, 1e-3);
  EXPECT_GT(log.wheel_position[last], 0.1);
}

TEST(CompliantContact, BadParametersAreRejectedNamingTheKeyAndTheValue) {
  const auto with = [](auto change) {
    ContactParams p;
    change(p);
    return message_of([&] { p.validate(); });
  };
  EXPECT_NE(with([](ContactParams& p) { p.tyre_stiffness = 0.0; })
                .find("tyre_stiffness must be a finite number > 0 N/m² (per metre of contact "
                      "length), got 0"),
            std::string::npos);
  EXPECT_NE(
      with([](ContactParams& p) { p.floor_stiffness = std::nan(""); }).find("floor_stiffness"),
      std::string::npos);
  EXPECT_NE(with([](ContactParams& p) {
              p.tyre_damping = -1.0;
            }).find("tyre_damping must be a finite number >= 0 s/m, got -1"),
            std::string::npos);
  EXPECT_NE(with([](ContactParams& p) {
              p.friction_coefficient = -0.1;
            }).find("friction_coefficient must be a finite number >= 0, got -0.1"),
            std::string::npos);
  EXPECT_NE(with([](ContactParams& p) { p.slip_velocity = 0.0; }).find("slip_velocity"),
            std::string::npos);

  FloorFeature step;
  step.kind = FloorFeature::Kind::kStep;
  step.start = 1.0;
  step.height = 0.01;
  step.edge_radius = 0.02;
  EXPECT_NE(message_of([&] {
              FloorProfile().add(step);
            }).find("step edge_radius must be <= |height| = 0.01 m (the face it rounds), got 0.02"),
            std::string::npos);
  step.edge_radius = 0.0;
  step.stiffness = -5.0;
  step.damping = 1.0;
  EXPECT_NE(message_of([&] { FloorProfile().add(step); })
                .find("step stiffness must be a finite number > 0 N/m² (per metre of contact "
                      "length), got -5"),
            std::string::npos);
  step.stiffness = 1e5;
  step.damping = -1.0;
  EXPECT_NE(message_of([&] {
              FloorProfile().add(step);
            }).find("step damping must be a finite number >= 0 s/m, got -1"),
            std::string::npos);

  // Too stiff for the plant step: more than 1000 substeps, named by its key.
  PlantParams plant;
  SimulationOptions options;
  options.duration = 0.01;
  options.contact.compliant = true;
  options.contact.tyre_stiffness = 1e14;
  options.contact.floor_stiffness = 1e14;
  ZeroCurrents controller;
  const std::string stiff = message_of([&] { simulate(plant, controller, FreeFloor(), options); });
  EXPECT_NE(stiff.find("contact.tyre_stiffness = 1e+14 N/m²"), std::string::npos) << stiff;
  EXPECT_NE(stiff.find("too stiff for plant_step = 0.001 s"), std::string::npos) << stiff;
}

}  // namespace
}  // namespace twowheel
