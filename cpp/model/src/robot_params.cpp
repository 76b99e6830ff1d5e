#include "twowheel/model/robot_params.hpp"

#include <string>

#include "twowheel/core/errors.hpp"

namespace twowheel {

namespace {

template <std::size_t N>
void require_each_positive(const std::array<double, N>& values, const char* name) {
  for (std::size_t i = 0; i < N; ++i) {
    require_positive(values[i], (std::string(name) + "[" + std::to_string(i) + "]").c_str());
  }
}

template <std::size_t N>
void require_each_non_negative(const std::array<double, N>& values, const char* name) {
  for (std::size_t i = 0; i < N; ++i) {
    require_non_negative(values[i], (std::string(name) + "[" + std::to_string(i) + "]").c_str());
  }
}

}  // namespace

void RobotParams::validate() const {
  require_positive(wheel_mass, "wheel_mass");
  require_positive(body_mass, "body_mass");
  require_each_positive(link_masses, "link_masses");
  require_positive(wheel_radius, "wheel_radius");
  require_positive(body_length, "body_length");
  require_each_positive(link_lengths, "link_lengths");
  require_non_negative(gravity, "gravity");
  require_non_negative(wheel_inertia, "wheel_inertia");
  require_non_negative(body_inertia, "body_inertia");
  require_each_non_negative(link_inertias, "link_inertias");
  require_each_non_negative(rotor_inertias, "rotor_inertias");
}

RobotParams RobotParams::paper() { return RobotParams{}; }

double RobotParams::total_mass() const {
  return wheel_mass + body_mass + link_masses[0] + link_masses[1] + link_masses[2];
}

bool RobotParams::operator==(const RobotParams& o) const {
  return wheel_mass == o.wheel_mass && body_mass == o.body_mass && link_masses == o.link_masses &&
         wheel_radius == o.wheel_radius && body_length == o.body_length &&
         link_lengths == o.link_lengths && gravity == o.gravity &&
         wheel_inertia == o.wheel_inertia && body_inertia == o.body_inertia &&
         link_inertias == o.link_inertias && rotor_inertias == o.rotor_inertias;
}

}  // namespace twowheel
