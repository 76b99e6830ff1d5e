#include "twowheel/model/robot_params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "twowheel/model/robot_model.hpp"

namespace twowheel {
namespace {

TEST(RobotParams, DefaultsAreTable6WithUniformDiskWheel) {
  const RobotParams p;
  EXPECT_EQ(p.wheel_mass, 8.5);
  EXPECT_EQ(p.body_mass, 13.0);
  EXPECT_EQ(p.link_masses, (std::array<double, 3>{1.06, 0.84, 0.5}));
  EXPECT_EQ(p.wheel_radius, 0.2);
  EXPECT_EQ(p.body_length, 0.125);
  EXPECT_EQ(p.link_lengths, (std::array<double, 3>{0.2, 0.2, 0.18}));
  EXPECT_DOUBLE_EQ(p.wheel_inertia, 0.5 * p.wheel_mass * p.wheel_radius * p.wheel_radius);
  EXPECT_EQ(p, RobotParams::paper());
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.total_mass(), 8.5 + 13.0 + 1.06 + 0.84 + 0.5);
}

struct FieldCase {
  std::string expected_name;
  std::function<void(RobotParams&, double)> set;
  bool zero_allowed;
};

std::vector<FieldCase> field_cases() {
  return {
      {"wheel_mass", [](RobotParams& p, double v) { p.wheel_mass = v; }, false},
      {"body_mass", [](RobotParams& p, double v) { p.body_mass = v; }, false},
      {"link_masses[1]", [](RobotParams& p, double v) { p.link_masses[1] = v; }, false},
      {"wheel_radius", [](RobotParams& p, double v) { p.wheel_radius = v; }, false},
      {"body_length", [](RobotParams& p, double v) { p.body_length = v; }, false},
      {"link_lengths[2]", [](RobotParams& p, double v) { p.link_lengths[2] = v; }, false},
      {"gravity", [](RobotParams& p, double v) { p.gravity = v; }, true},
      {"wheel_inertia", [](RobotParams& p, double v) { p.wheel_inertia = v; }, true},
      {"body_inertia", [](RobotParams& p, double v) { p.body_inertia = v; }, true},
      {"link_inertias[0]", [](RobotParams& p, double v) { p.link_inertias[0] = v; }, true},
      {"rotor_inertias[3]", [](RobotParams& p, double v) { p.rotor_inertias[3] = v; }, true},
  };
}

void expect_rejected(const FieldCase& field, double value, const std::string& shown) {
  RobotParams p;
  field.set(p, value);
  try {
    RobotModel model(p);
    ADD_FAILURE() << field.expected_name << " = " << shown << " was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(field.expected_name), std::string::npos) << message;
    EXPECT_NE(message.find("got " + shown), std::string::npos) << message;
  }
}

TEST(RobotParams, InvalidValuesNameTheFieldAndTheValue) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const FieldCase& field : field_cases()) {
    expect_rejected(field, -1.5, "-1.5");
    expect_rejected(field, std::nan(""), "nan");
    expect_rejected(field, inf, "inf");
    expect_rejected(field, -inf, "-inf");
    RobotParams p;
    field.set(p, 0.0);
    if (field.zero_allowed) {
      EXPECT_NO_THROW(RobotModel{p}) << field.expected_name;
    } else {
      expect_rejected(field, 0.0, "0");
    }
  }
}

}  // namespace
}  // namespace twowheel
