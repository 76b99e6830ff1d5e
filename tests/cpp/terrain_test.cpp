// The floor profile, the centre path, the dynamics on it and the hybrid contact (impacts and
// wedging at kinks): each against geometry, a conservation law or a closed-form statics result.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Cholesky>

#include "twowheel/model/robot_model.hpp"
#include "twowheel/terrain/centre_path.hpp"
#include "twowheel/terrain/floor_contact.hpp"
#include "twowheel/terrain/floor_profile.hpp"

namespace twowheel {
namespace {

constexpr double kPi = 3.14159265358979323846;

RobotParams robot_with_inertias() {
  RobotParams p;
  p.body_inertia = 0.05;
  p.link_inertias = {0.01, 0.01, 0.005};
  return p;
}

// The wheel angle φ that puts the axle at arc length σ (m).
double wheel_angle(double sigma, double radius) { return sigma / radius; }

// q with the wheel at angle φ and the given absolute link angles (body, links).
Vector5 posture(double phi, double body, double arm1 = 0.0, double arm2 = 0.0, double arm3 = 0.0) {
  Vector5 q;
  q << phi - body, body, arm1, arm2, arm3;
  return q;
}

TEST(FloorProfile, HeightsOfStepsRampsAndBumps) {
  FloorProfile floor;
  floor.add_step(1.0, 0.03).add_ramp(2.0, 1.0, 0.1).add_bump(4.0, 1.0, 0.05).add_step(6.0, -0.13);
  EXPECT_DOUBLE_EQ(floor.height(0.5), 0.0);
  EXPECT_DOUBLE_EQ(floor.height(1.5), 0.03);
  EXPECT_NEAR(floor.height(2.5), 0.08, 1e-12);
  EXPECT_NEAR(floor.height(3.5), 0.13, 1e-12);
  EXPECT_NEAR(floor.height(4.5), 0.18, 1e-12);  // the crest
  EXPECT_NEAR(floor.height(5.5), 0.13, 1e-12);
  EXPECT_NEAR(floor.height(7.0), 0.0, 1e-12);
  EXPECT_NEAR(floor.final_height(), 0.0, 1e-15);
  // The bump's slope is continuous: compare one-sided difference quotients along it.
  for (double x = 4.0; x <= 5.0; x += 0.01) {
    const double d = 1e-6;
    const double left = (floor.height(x) - floor.height(x - d)) / d;
    const double right = (floor.height(x + d) - floor.height(x)) / d;
    EXPECT_NEAR(left, right, 1e-4) << "x = " << x;
  }
}

TEST(FloorProfile, RejectsOverlapsAndBadValues) {
  FloorProfile floor;
  floor.add_ramp(1.0, 1.0, 0.1);
  EXPECT_THROW(floor.add_step(1.5, 0.1), std::invalid_argument);
  EXPECT_THROW(FloorProfile().add_step(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(FloorProfile().add_step(std::nan(""), 0.1), std::invalid_argument);
  EXPECT_THROW(FloorProfile().add_ramp(0.0, -1.0, 0.1), std::invalid_argument);
  EXPECT_THROW(FloorProfile().add_bump(0.0, 0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(FloorProfile().add_roughness(0.0, 1.0, 0.01, 0.0, 1), std::invalid_argument);
  try {
    FloorProfile().add_step(2.0, 0.1).add_step(1.0, 0.1);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps"), std::string::npos) << e.what();
  }
}

// The field list of each kind: its keys in order, each written through its member pointer
// onto the FloorFeature member it stands for (a ramp's rise is its height, a bump's width its
// length), and no key for a member the kind does not have.
template <class F>
std::vector<std::string> write_fields(F& feature) {
  std::vector<std::string> names;
  double value = 1.0;
  F::visit_fields([&](const char* name, auto member) {
    names.emplace_back(name);
    feature.*member = static_cast<std::remove_reference_t<decltype(feature.*member)>>(value);
    value += 1.0;
  });
  return names;
}

TEST(FloorFeature, EachKindsFieldListNamesItsKeysAndWritesTheMembersTheyStandFor) {
  using Names = std::vector<std::string>;
  FloorStep step;
  EXPECT_EQ(write_fields(step), (Names{"start", "height", "stiffness", "damping", "edge_radius"}));
  EXPECT_EQ(step.kind, FloorFeature::Kind::kStep);
  EXPECT_EQ(step.start, 1.0);
  EXPECT_EQ(step.height, 2.0);
  EXPECT_EQ(step.edge_radius, 5.0);
  EXPECT_EQ(FloorStep::kRequiredFields, 2u);

  FloorRamp ramp;
  EXPECT_EQ(write_fields(ramp), (Names{"start", "length", "rise", "stiffness", "damping"}));
  EXPECT_EQ(ramp.kind, FloorFeature::Kind::kRamp);
  EXPECT_EQ(ramp.length, 2.0);
  EXPECT_EQ(ramp.height, 3.0);  // the rise
  EXPECT_EQ(ramp.stiffness, 4.0);
  EXPECT_EQ(ramp.damping, 5.0);
  EXPECT_EQ(ramp.edge_radius, 0.0);  // no key: a ramp has no edge

  FloorBump bump;
  EXPECT_EQ(write_fields(bump), (Names{"start", "width", "height", "stiffness", "damping"}));
  EXPECT_EQ(bump.length, 2.0);  // the width
  EXPECT_EQ(bump.height, 3.0);

  FloorRoughness rough;
  EXPECT_EQ(write_fields(rough),
            (Names{"start", "length", "amplitude", "cell", "seed", "stiffness", "damping"}));
  EXPECT_EQ(rough.height, 3.0);  // the amplitude
  EXPECT_EQ(rough.cell, 4.0);
  EXPECT_EQ(rough.seed, 5u);
  EXPECT_EQ(FloorRoughness::kRequiredFields, 5u);
}

// A feature's own checks are the profile's: validate() refuses what add() refuses on its own,
// and leaves to add() only where the feature goes.
TEST(FloorFeature, ValidateRefusesWhatTheProfileRefusesOfTheFeatureAlone) {
  FloorRamp ramp;
  ramp.start = 1.0, ramp.length = 0.0, ramp.height = 0.1;
  EXPECT_THROW(ramp.validate(), std::invalid_argument);
  EXPECT_THROW(FloorProfile().add(ramp), std::invalid_argument);
  ramp.length = 1.0;
  EXPECT_NO_THROW(ramp.validate());
  FloorProfile floor;
  floor.add_step(3.0, 0.01);
  EXPECT_THROW(floor.add(ramp), std::invalid_argument);  // valid alone, but before the step
  FloorStep step;
  step.start = 1.0, step.height = 0.01, step.stiffness = 1e5;  // damping unset
  EXPECT_THROW(step.validate(), std::invalid_argument);
  step.damping = 1.0;
  EXPECT_NO_THROW(step.validate());
}

TEST(FloorProfile, RoughnessIsSeeded) {
  FloorProfile a, b, c;
  a.add_roughness(1.0, 2.0, 0.01, 0.05, 7);
  b.add_roughness(1.0, 2.0, 0.01, 0.05, 7);
  c.add_roughness(1.0, 2.0, 0.01, 0.05, 8);
  double differs = 0.0;
  for (double x = 1.0; x < 3.0; x += 0.013) {
    EXPECT_EQ(a.height(x), b.height(x));
    EXPECT_LE(std::abs(a.height(x)), 0.01 + 1e-15);
    differs = std::max(differs, std::abs(a.height(x) - c.height(x)));
  }
  EXPECT_GT(differs, 1e-3);
}

// A profile of every kind of feature, `n` of each in turn, from a seeded generator.
FloorProfile mixed_profile(int n, unsigned seed) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> height(-0.03, 0.03), gap(0.05, 0.4);
  FloorProfile floor;
  double x = 0.5;
  for (int i = 0; i < n; ++i) {
    double h = height(engine);
    if (std::abs(h) < 1e-3) h = 1e-3;
    switch (i % 4) {
      case 0:
        floor.add_step(x, h);
        x += gap(engine);
        break;
      case 1:
        floor.add_ramp(x, 0.3, h);
        x += 0.3 + gap(engine);
        break;
      case 2:
        floor.add_bump(x, 0.4, 0.5 * h);
        x += 0.4 + gap(engine);
        break;
      default:
        floor.add_roughness(x, 0.5, std::abs(h), 0.05, seed + i);
        x += 0.5 + gap(engine);
    }
  }
  return floor;
}

// The profile's height as the highest piece over x, every piece looked at (the definition),
// each piece's height computed another way than FloorProfile::height's: a segment's as the
// weighted mean of its ends' heights, an arc's from the angle of x seen from its centre. The
// two agree to round-off (1e-12 m here) where the bisection finds the same pieces; a piece it
// misses or adds costs the difference of two pieces' heights, millimetres on this floor.
double height_of_every_piece(const FloorProfile& floor, double x) {
  const auto& pieces = floor.pieces();
  if (pieces.empty() || x < pieces.front().start.x()) return 0.0;
  if (x > pieces.back().end.x()) return floor.final_height();
  double best = -std::numeric_limits<double>::infinity();
  for (const ProfilePiece& p : pieces) {
    const double x0 = std::min(p.start.x(), p.end.x()), x1 = std::max(p.start.x(), p.end.x());
    if (x < x0 || x > x1) continue;
    double z;
    if (!p.is_arc && x1 - x0 < 1e-15) {
      z = std::max(p.start.y(), p.end.y());  // vertical: its top
    } else if (!p.is_arc) {
      const double a = p.start.x(), b = p.end.x();
      z = ((b - x) * p.start.y() + (x - a) * p.end.y()) / (b - a);
    } else {
      const double angle = std::acos(std::clamp((x - p.centre.x()) / p.radius, -1.0, 1.0));
      z = p.centre.y() + (p.concave ? -1.0 : 1.0) * p.radius * std::sin(angle);
    }
    best = std::max(best, z);
  }
  return best;
}

TEST(FloorProfile, BisectedHeightEqualsTheHighestPieceEverywhere) {
  const FloorProfile floor = mixed_profile(40, 3);
  std::mt19937 engine(5);
  std::uniform_real_distribution<double> where(-1.0, floor.end() + 1.0);
  for (int i = 0; i < 5000; ++i) {
    const double x = where(engine);
    ASSERT_NEAR(floor.height(x), height_of_every_piece(floor, x), 1e-12) << "x = " << x;
  }
  // On the vertices themselves, where a vertical step has two pieces at one x.
  for (const ProfilePiece& p : floor.pieces()) {
    for (const double x : {p.start.x(), p.end.x()}) {
      ASSERT_NEAR(floor.height(x), height_of_every_piece(floor, x), 1e-12) << "x = " << x;
    }
  }
}

TEST(FloorProfile, PiecesJoinEndToEndAndRunLeftToRight) {
  const FloorProfile floor = mixed_profile(60, 11);
  const auto& pieces = floor.pieces();
  ASSERT_GT(pieces.size(), 250u);
  for (std::size_t i = 1; i < pieces.size(); ++i) {
    ASSERT_LE((pieces[i].start - pieces[i - 1].end).norm(), 1e-12) << "piece " << i;
    ASSERT_GE(pieces[i].end.x(), pieces[i].start.x() - 1e-15) << "piece " << i;
  }
}

TEST(FloorProfile, ARejectedFeatureLeavesTheProfileAsItWas) {
  FloorProfile floor = mixed_profile(9, 2);
  const double x = floor.end() + 0.5;
  floor.add_step(x, 0.02);
  const std::vector<ProfilePiece> before = floor.pieces();
  const std::vector<FloorFeature> features = floor.features();
  const double end = floor.end(), level = floor.final_height();
  // A step down at the same place folds the floor back: rejected after its vertices went in
  // (the last vertex's merge included), so every part must be restored.
  EXPECT_THROW(floor.add_step(x, -0.02), std::invalid_argument);
  ASSERT_EQ(floor.pieces().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(floor.pieces()[i].start, before[i].start) << "piece " << i;
    EXPECT_EQ(floor.pieces()[i].end, before[i].end) << "piece " << i;
    EXPECT_EQ(floor.pieces()[i].is_arc, before[i].is_arc) << "piece " << i;
  }
  EXPECT_EQ(floor.features().size(), features.size());
  EXPECT_EQ(floor.end(), end);
  EXPECT_EQ(floor.final_height(), level);
  // The profile still takes features after the rejection, as if it never happened.
  FloorProfile twin = mixed_profile(9, 2);
  twin.add_step(x, 0.02).add_bump(x + 0.5, 0.4, 0.01);
  floor.add_bump(x + 0.5, 0.4, 0.01);
  ASSERT_EQ(floor.pieces().size(), twin.pieces().size());
  for (std::size_t i = 0; i < twin.pieces().size(); ++i) {
    EXPECT_EQ(floor.pieces()[i].end, twin.pieces()[i].end) << "piece " << i;
  }
}

TEST(FloorProfile, AddingAFeatureRebuildsOnlyTheLastPieces) {
  // What makes building linear in the features (benchmarks: BM_FloorProfileBuild): adding a
  // step to a long profile leaves every piece but the last two (the level floor's end, and the
  // line into it shortened by a new fillet) as it was, bit for bit.
  FloorProfile floor = mixed_profile(200, 7);
  const std::vector<ProfilePiece> before = floor.pieces();
  floor.add_step(floor.end() + 0.5, 0.01);
  const auto& after = floor.pieces();
  ASSERT_GT(after.size(), before.size());
  std::size_t unchanged = 0;
  while (unchanged < before.size() && after[unchanged].start == before[unchanged].start &&
         after[unchanged].end == before[unchanged].end) {
    ++unchanged;
  }
  EXPECT_GE(unchanged + 2, before.size());
}

// The centre path of a step of height h < R: level at R, a kink where the wheel touches the
// edge, an arc of radius R about the edge, level at R + h.
TEST(CentrePath, StepUpIsLevelKinkArcLevel) {
  const double r = 0.2, h = 0.05, edge = 1.0;
  FloorProfile floor;
  floor.add_step(edge, h);
  const CentrePath path(floor, r);
  ASSERT_EQ(path.kinks().size(), 1u);
  const double reach = std::sqrt(r * r - (r - h) * (r - h));  // edge to axle, horizontally
  const CentrePathPoint at_kink = path.at(wheel_angle(path.kinks()[0], r), 1);
  EXPECT_NEAR(path.kinks()[0], edge - reach, 1e-12);  // σ = x on the level floor before
  EXPECT_NEAR(at_kink.position.x(), edge - reach, 1e-12);
  EXPECT_NEAR(at_kink.position.y(), r, 1e-12);
  EXPECT_NEAR(path.kink_angle(0), std::asin(reach / r), 1e-9);
  // The arc about the edge: its length is R·β, after it the level top at R + h.
  const double top = path.kinks()[0] + r * std::asin(reach / r);
  const CentrePathPoint on_top = path.at(wheel_angle(top + 0.3, r));
  EXPECT_NEAR(on_top.position.y(), r + h, 1e-12);
  EXPECT_NEAR(on_top.position.x(), edge + 0.3, 1e-9);
  // Everywhere: rolling without slip (|dc/dφ| = R), at distance >= R from the floor, and the
  // arc length matches the distance travelled along the path.
  for (double sigma = 0.5; sigma < 1.6; sigma += 1e-3) {
    const CentrePathPoint p = path.at(wheel_angle(sigma, r));
    EXPECT_NEAR(p.tangent.norm(), r, 1e-12);
    const double dz = p.position.y() - floor.height(p.position.x());
    EXPECT_GE(dz, r - 1e-9);
    if (sigma < path.kinks()[0] && sigma + 1e-3 > path.kinks()[0]) continue;  // the corner
    const CentrePathPoint next = path.at(wheel_angle(sigma + 1e-3, r));
    EXPECT_NEAR((next.position - p.position).norm(), 1e-3, 1e-8);
  }
}

// The 2 m limit is for floors with features; a level floor takes any wheel (a 3 m wheel made
// simulate() raise on a flat floor until the property test of scenario files found it).
TEST(CentrePath, ALevelFloorTakesAnyWheelAFloorWithFeaturesUpToTwoMetres) {
  const CentrePath level(FloorProfile(), 3.0);
  EXPECT_TRUE(level.is_flat());
  EXPECT_EQ(level.at(1.0).position, Vector2(3.0, 3.0));
  FloorProfile stepped;
  stepped.add_step(1.0, 0.05);
  EXPECT_NO_THROW(CentrePath(stepped, 2.0));
  EXPECT_THROW(CentrePath(stepped, 3.0), std::invalid_argument);
}

TEST(CentrePath, RejectsAFaceAsHighAsTheWheel) {
  FloorProfile up, down;
  up.add_step(1.0, 0.25);
  down.add_step(1.0, 0.1).add_step(2.0, -0.3);
  EXPECT_THROW(CentrePath(up, 0.2), std::invalid_argument);
  EXPECT_THROW(CentrePath(down, 0.2), std::invalid_argument);
  EXPECT_NO_THROW(CentrePath(up, 0.3));
}

TEST(CentrePath, SmoothBumpHasNoKinkAndAPathCloseToTheFloorOffset) {
  FloorProfile floor;
  floor.add_bump(1.0, 1.0, 0.05);  // arcs of 1.3 m >> R: a smooth path
  EXPECT_NEAR(FloorProfile::bump_radius(1.0, 0.05), (1.0 + 4 * 0.0025) / (16 * 0.05), 1e-12);
  const CentrePath path(floor, 0.2);
  EXPECT_TRUE(path.kinks().empty());
  // The crest: the wheel's centre is R above the top.
  double highest = 0.0;
  for (double sigma = 0.0; sigma < 3.0; sigma += 1e-3) {
    highest = std::max(highest, path.at(wheel_angle(sigma, 0.2)).position.y());
  }
  EXPECT_NEAR(highest, 0.25, 1e-6);
}

TEST(TerrainDynamics, LevelPathEqualsTheFlatFloorModel) {
  const RobotModel model(robot_with_inertias());
  FloorProfile far_step;
  far_step.add_step(1000.0, 0.05);
  const CentrePath path(far_step, model.params().wheel_radius);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Vector5 q, dq, tau;
    for (int i = 0; i < 5; ++i) q[i] = 2.0 * u(rng), dq[i] = 3.0 * u(rng), tau[i] = 5.0 * u(rng);
    const CentrePathPoint p = path.at(q[0] + q[1]);
    EXPECT_LE((model.mass_matrix(model.kinematics(q, p)) - model.mass_matrix(q)).norm(), 1e-12);
    EXPECT_LE(
        (model.coriolis_centrifugal(model.kinematics(q, p), dq) - model.coriolis_centrifugal(q, dq))
            .norm(),
        1e-12);
    EXPECT_LE((model.gravity(model.kinematics(q, p)) - model.gravity(q)).norm(), 1e-12);
    EXPECT_LE((model.forward_dynamics(model.kinematics(q, p), dq, tau, 3.0) -
               model.forward_dynamics(q, dq, tau, 3.0))
                  .norm(),
              1e-12);
    EXPECT_LE((model.mass_positions(model.kinematics(q, p)) - model.mass_positions(q)).norm(),
              1e-12);
  }
}

// M on a curved path is the Hessian in q̇ of the kinetic energy computed from the masses'
// velocities alone (finite differences of their positions along the path).
TEST(TerrainDynamics, MassMatrixIsTheKineticEnergyOfTheMassesOnThePath) {
  RobotParams params = robot_with_inertias();
  const RobotModel model(params);
  FloorProfile floor;
  floor.add_bump(0.0, 0.8, 0.06);
  const CentrePath path(floor, params.wheel_radius);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double masses[5] = {params.wheel_mass, params.body_mass, params.link_masses[0],
                            params.link_masses[1], params.link_masses[2]};
  for (int trial = 0; trial < 20; ++trial) {
    Vector5 q, dq;
    for (int i = 0; i < 5; ++i) q[i] = u(rng), dq[i] = 2.0 * u(rng);
    q[0] = (0.4 + 0.3 * u(rng)) / params.wheel_radius - q[1];  // on the bump
    const auto positions = [&](const Vector5& qq) {
      return model.mass_positions(model.kinematics(qq, path.at(qq[0] + qq[1])));
    };
    const double d = 1e-6;
    const MassPositions v = (positions(q + d * dq) - positions(q - d * dq)) / (2.0 * d);
    double energy = 0.0;
    for (int k = 0; k < 5; ++k) energy += 0.5 * masses[k] * v.row(k).squaredNorm();
    const double phi_rate = dq[0] + dq[1];
    double omega = 0.0;
    const double spins[4] = {params.body_inertia, params.link_inertias[0], params.link_inertias[1],
                             params.link_inertias[2]};
    for (int j = 0; j < 4; ++j) {
      omega += dq[1 + j];
      energy += 0.5 * spins[j] * omega * omega;
    }
    energy += 0.5 * params.wheel_inertia * phi_rate * phi_rate;
    energy += 0.5 * params.rotor_inertias[0] * dq[0] * dq[0];
    for (int j = 0; j < 3; ++j)
      energy += 0.5 * params.rotor_inertias[1 + j] * dq[2 + j] * dq[2 + j];
    const CentrePathPoint p = path.at(q[0] + q[1]);
    EXPECT_NEAR(model.kinetic_energy(model.kinematics(q, p), dq), energy,
                1e-7 * std::max(1.0, energy));
    // G is the gradient of the potential energy along the path.
    for (int i = 0; i < 5; ++i) {
      Vector5 e = Vector5::Zero();
      e[i] = d;
      const double numeric =
          (model.potential_energy(model.kinematics(q + e, path.at(q[0] + q[1] + e[0] + e[1]))) -
           model.potential_energy(model.kinematics(q - e, path.at(q[0] + q[1] - e[0] - e[1])))) /
          (2.0 * d);
      EXPECT_NEAR(model.gravity(model.kinematics(q, p))[i], numeric, 1e-6);
    }
  }
}

// The floor's torque about the axle is what the wheel's own rotation needs:
// I_w φ̈ = τ_w + τ_floor (no rotor inertia, so the motor acts on the wheel alone).
TEST(TerrainDynamics, FloorReactionBalancesTheWheelsRotationAndCarriesTheWeight) {
  RobotParams params = robot_with_inertias();
  params.rotor_inertias = {0.0, 0.0, 0.0, 0.0};
  const RobotModel model(params);
  FloorProfile floor;
  floor.add_bump(0.0, 0.8, 0.06);
  const CentrePath path(floor, params.wheel_radius);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Vector5 q, dq, tau;
    for (int i = 0; i < 5; ++i) q[i] = u(rng), dq[i] = 2.0 * u(rng), tau[i] = 4.0 * u(rng);
    tau[1] = 0.0;
    q[0] = (0.4 + 0.4 * u(rng)) / params.wheel_radius - q[1];
    const CentrePathPoint p = path.at(q[0] + q[1]);
    const double force = 5.0 * u(rng);
    const Vector5 ddq = model.forward_dynamics(model.kinematics(q, p), dq, tau, force);
    const FloorReaction r = model.floor_reaction(model.kinematics(q, p), dq, ddq, force);
    EXPECT_NEAR(params.wheel_inertia * (ddq[0] + ddq[1]), tau[0] + r.axle_torque, 1e-9);
    EXPECT_NEAR(r.force.norm(), std::hypot(r.normal, r.tangential), 1e-9);
  }
  // Hanging at rest on the level floor: the floor carries the whole weight.
  const Vector5 hanging = posture(0.0, kPi);
  const CentrePathPoint level = CentrePathPoint::flat(params.wheel_radius, hanging[0] + hanging[1]);
  const FloorReaction rest =
      model.floor_reaction(model.kinematics(hanging, level), Vector5::Zero(), Vector5::Zero(), 0.0);
  EXPECT_NEAR(rest.normal, model.total_mass() * params.gravity, 1e-9);
  EXPECT_NEAR(rest.tangential, 0.0, 1e-12);
}

// With no input and no friction, rolling over a smooth bump conserves energy.
TEST(FloorContactTest, EnergyIsConservedOverASmoothBump) {
  const RobotModel model(robot_with_inertias());
  FloorProfile floor;
  floor.add_bump(0.5, 1.0, 0.05);
  FloorContact contact(model, floor);
  const double r = model.params().wheel_radius;
  // Hanging below the axle (a stable pendulum), rolling at 1 m/s towards the bump.
  FloorContact::State x;
  x << posture(0.0, kPi, 0.3, -0.2, 0.1), Vector5::Zero();
  x[5] = 1.0 / r;  // θ̇w: the wheel turns, the body hangs still
  contact.reset(x.head<5>());
  const FloorContact::Forces none = [](double, const Vector5&, const Vector5&, Vector5& tau,
                                       double& force) { tau.setZero(), force = 0.0; };
  const auto energy = [&]() {
    return contact.kinetic_energy(x.head<5>(), x.tail<5>()) + contact.potential_energy(x.head<5>());
  };
  const double start = energy(), kinetic = contact.kinetic_energy(x.head<5>(), x.tail<5>());
  double worst = 0.0, highest = 0.0;
  const double h = 2.5e-4;
  for (int k = 0; k < 16000; ++k) {
    contact.step(k * h, x, h, none);
    worst = std::max(worst, std::abs(energy() - start));
    highest = std::max(highest, contact.path_point(x.head<5>()).position.y());
  }
  EXPECT_NEAR(highest, r + 0.05, 1e-4);  // it went over the crest
  EXPECT_GT(r * (x[0] + x[1]), 1.6);     // and beyond the bump
  EXPECT_EQ(contact.impact_count(), 0);
  // The bound is 1e-6; the integrator does far better (5e-10) because it keeps one
  // piece of the path per RK4 step (docs/terrain.md): without that it was 1.7e-6.
  EXPECT_LE(worst, 1e-8 * kinetic) << "worst energy error " << worst << " J";
  std::printf("energy error over the bump: %.3g of the initial kinetic energy\n", worst / kinetic);
}

// Climbing a step: the potential energy rises by m g h, and the work of the push equals the
// energy gained plus what the impact at the step's foot removed.
TEST(FloorContactTest, ClimbingAStepRaisesThePotentialByMghAndBalancesEnergy) {
  RobotParams params = robot_with_inertias();
  const RobotModel model(params);
  const double r = params.wheel_radius, h = 0.04, push = 60.0;
  FloorProfile floor;
  floor.add_step(0.6, h);
  FloorContact contact(model, floor);
  const Vector5 q0 = posture(0.0, kPi);
  // Potential of the same posture below and on top of the step.
  const double below =
      model.potential_energy(model.kinematics(q0, contact.path().at(q0[0] + q0[1])));
  Vector5 q_top = posture(wheel_angle(1.5, r), kPi);
  const double above =
      model.potential_energy(model.kinematics(q_top, contact.path().at(q_top[0] + q_top[1])));
  EXPECT_NEAR(above - below, model.total_mass() * params.gravity * h, 1e-10);

  FloorContact::State x;
  x << q0, Vector5::Zero();
  contact.reset(q0);
  const FloorContact::Forces forces = [&](double, const Vector5&, const Vector5&, Vector5& tau,
                                          double& force) { tau.setZero(), force = push; };
  const auto energy = [&]() {
    return contact.kinetic_energy(x.head<5>(), x.tail<5>()) + contact.potential_energy(x.head<5>());
  };
  const double e0 = energy(), x0 = contact.path_point(x.head<5>()).position.x();
  const double dt = 2.5e-4;
  int k = 0;
  while (contact.path_point(x.head<5>()).position.x() < 0.9 && k < 40000)
    contact.step(k++ * dt, x, dt, forces);
  ASSERT_LT(k, 40000) << "the wheel did not get over the step";
  EXPECT_NEAR(contact.path_point(x.head<5>()).position.y(), r + h, 1e-12);
  EXPECT_GE(contact.impact_count(), 1);
  EXPECT_GT(contact.impact_energy_loss(), 0.0);
  const double work = push * (contact.path_point(x.head<5>()).position.x() - x0);
  EXPECT_NEAR(energy() - e0 + contact.impact_energy_loss(), work, 1e-6 * work);
}

// Statics of a wheel against a step's edge: the horizontal force on the axle that lifts it
// from the floor is W·√(h(2R−h))/(R−h).
TEST(FloorContactTest, HorizontalForceToClimbAStepEdgeMatchesStatics) {
  const RobotModel model(robot_with_inertias());
  const double r = model.params().wheel_radius;
  for (double h : {0.01, 0.05, 0.1, 0.15}) {
    FloorProfile floor;
    floor.add_step(1.0, h);
    FloorContact contact(model, floor);
    const double weight = model.total_mass() * model.params().gravity;
    const double statics = weight * std::sqrt(h * (2 * r - h)) / (r - h);
    // The hanging robot (its COG below the axle) pushed into the corner.
    const double phi = contact.path().kinks()[0] / r;
    const Vector5 q = posture(phi, kPi);
    const CentrePathPoint edge = contact.path().at(phi, 1);
    const double holding = model.gravity(model.kinematics(q, edge))[kWheel] / edge.tangent.x();
    // The issue asks for 2 %; on the exact centre path the two agree to round-off.
    EXPECT_NEAR(holding, statics, 1e-9 * statics) << "h = " << h;
    // Dynamically: from rest in the corner, 2 % less force leaves it there, 2 % more climbs.
    for (double factor : {0.98, 1.02}) {
      FloorContact::State x;
      x << q, Vector5::Zero();
      x[kWheel] -= 1e-9 / r;  // just before the kink
      contact.reset(x.head<5>());
      const FloorContact::Forces forces = [&](double, const Vector5&, const Vector5&, Vector5& tau,
                                              double& force) {
        tau.setZero();
        force = factor * statics;
      };
      const auto energy = [&]() {
        return contact.kinetic_energy(x.head<5>(), x.tail<5>()) +
               contact.potential_energy(x.head<5>());
      };
      const double e0 = energy(), x0 = contact.path_point(x.head<5>()).position.x();
      for (int k = 0; k < 2000; ++k) contact.step(k * 2.5e-4, x, 2.5e-4, forces);
      const double rise = contact.path_point(x.head<5>()).position.y() - r;
      if (factor < 1.0) {
        EXPECT_TRUE(contact.wedged()) << "h = " << h;
        EXPECT_NEAR(rise, 0.0, 1e-9) << "h = " << h;
      } else {
        EXPECT_GT(rise, 0.5 * h) << "h = " << h;
      }
      // Wedged or climbing, the push's work is the energy gained plus what the impacts took.
      const double work = factor * statics * (contact.path_point(x.head<5>()).position.x() - x0);
      EXPECT_GE(contact.impact_energy_loss(), 0.0);
      EXPECT_NEAR(energy() - e0 + contact.impact_energy_loss(), work,
                  1e-6 * std::max(1.0, std::abs(work)))
          << "h = " << h << ", factor " << factor;
    }
  }
}

// A wedged wheel pulled back leaves the corner backwards and rolls away on the floor.
TEST(FloorContactTest, AWedgedWheelPulledBackLeavesTheCornerBackwards) {
  const RobotModel model(robot_with_inertias());
  const double r = model.params().wheel_radius, h = 0.05;
  FloorProfile floor;
  floor.add_step(1.0, h);
  FloorContact contact(model, floor);
  const double phi = contact.path().kinks()[0] / r;
  FloorContact::State x;
  x << posture(phi, kPi), Vector5::Zero();
  x[kWheel] -= 1e-9 / r;
  contact.reset(x.head<5>());
  double push = 50.0;  // below the ≈ 80 N that would lift it over this edge
  const FloorContact::Forces forces = [&](double, const Vector5&, const Vector5&, Vector5& tau,
                                          double& force) { tau.setZero(), force = push; };
  int k = 0;
  for (; k < 2000; ++k) contact.step(k * 2.5e-4, x, 2.5e-4, forces);
  ASSERT_TRUE(contact.wedged());
  push = -20.0;
  for (int i = 0; i < 400; ++i, ++k) contact.step(k * 2.5e-4, x, 2.5e-4, forces);
  EXPECT_FALSE(contact.wedged());
  EXPECT_EQ(contact.stretch(), 0);
  EXPECT_LT(contact.path_point(x.head<5>()).position.x(), 1.0 - std::sqrt(h * (2 * r - h)) - 1e-3);
  EXPECT_LT(x[kWheel + 5] + x[kBody + 5], 0.0);  // rolling backwards
}

// Fine roughness at speed: several kinks in some steps. With no input the energy only goes
// into the impacts.
TEST(FloorContactTest, EnergyBalancesOverRoughnessWithManyImpacts) {
  const RobotModel model(robot_with_inertias());
  FloorProfile floor;
  floor.add_roughness(0.3, 1.0, 0.0005, 0.002, 4);
  FloorContact contact(model, floor);
  const double r = model.params().wheel_radius;
  FloorContact::State x;
  x << posture(0.0, kPi), Vector5::Zero();
  x[kWheel + 5] = 3.0 / r;  // 3 m/s, the body hanging still
  contact.reset(x.head<5>());
  const FloorContact::Forces none = [](double, const Vector5&, const Vector5&, Vector5& tau,
                                       double& force) { tau.setZero(), force = 0.0; };
  const auto energy = [&]() {
    return contact.kinetic_energy(x.head<5>(), x.tail<5>()) + contact.potential_energy(x.head<5>());
  };
  const double e0 = energy();
  for (int k = 0; k < 4000 && contact.path_point(x.head<5>()).position.x() < 1.5; ++k) {
    contact.step(k * 2.5e-4, x, 2.5e-4, none);
    ASSERT_TRUE(x.allFinite()) << "step " << k;
  }
  EXPECT_GT(contact.path_point(x.head<5>()).position.x(), 1.3);  // it went over
  EXPECT_GT(contact.impact_count(), 50);
  EXPECT_GT(contact.impact_energy_loss(), 0.0);
  EXPECT_NEAR(energy() + contact.impact_energy_loss(), e0, 1e-6 * e0);
}

// What the simulator hands the step (the start's kinematics and rate) changes nothing: over
// roughness with many impacts, the two runs agree to the bit.
TEST(FloorContactTest, AStepGivenItsStartIsTheSameToTheBit) {
  const RobotModel model(robot_with_inertias());
  FloorProfile floor;
  floor.add_roughness(0.3, 1.0, 0.0005, 0.002, 4);
  FloorContact given(model, floor), computed(model, floor);
  const double r = model.params().wheel_radius;
  FloorContact::State x;
  x << posture(0.0, kPi), Vector5::Zero();
  x[kWheel + 5] = 3.0 / r;
  FloorContact::State y = x;
  given.reset(x.head<5>());
  computed.reset(y.head<5>());
  const FloorContact::Forces push = [](double t, const Vector5&, const Vector5&, Vector5& tau,
                                       double& force) { tau.setZero(), force = 5.0 * std::sin(t); };
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 2.5e-4;
    FloorContact::StepStart start;
    start.anchor = given.kinematics(x.head<5>());
    Vector5 tau;
    double force;
    push(t, x.head<5>(), x.tail<5>(), tau, force);
    start.rate << x.tail<5>(), given.acceleration(start.anchor, x.tail<5>(), tau, force);
    given.step(t, x, 2.5e-4, push, &start);
    computed.step(t, y, 2.5e-4, push);
    ASSERT_TRUE((x.array() == y.array()).all()) << "step " << k;
  }
  EXPECT_GT(given.impact_count(), 50);
  EXPECT_EQ(given.impact_count(), computed.impact_count());
}

TEST(FloorContactTest, ImpactsNeverGainEnergy) {
  const RobotModel model(robot_with_inertias());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vector5 q, dq;
    for (int i = 0; i < 5; ++i) q[i] = u(rng), dq[i] = 3.0 * u(rng);
    const double r = model.params().wheel_radius;
    const double a = 1.2 * u(rng), b = 1.2 * u(rng);
    const Vector2 before(r * std::cos(a), r * std::sin(a)), after(r * std::cos(b), r * std::sin(b));
    CentrePathPoint p;
    p.tangent = after;
    const Vector5 post = model.mass_matrix(model.kinematics(q, p))
                             .llt()
                             .solve(model.impact_momentum_map(q, before, after) * dq);
    CentrePathPoint pre;
    pre.tangent = before;
    EXPECT_LE(model.kinetic_energy(model.kinematics(q, p), post),
              model.kinetic_energy(model.kinematics(q, pre), dq) + 1e-12);
    // Equal tangents: no impact at all.
    EXPECT_LE(
        (model.impact_momentum_map(q, before, before) - model.mass_matrix(model.kinematics(q, pre)))
            .norm(),
        1e-12);
  }
}

}  // namespace
}  // namespace twowheel
