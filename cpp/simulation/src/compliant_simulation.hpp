#pragma once
// simulate()'s loop for SimulationOptions::contact.compliant (compliant_simulation.cpp): called
// by simulate() after it has validated the plant and the options. Private to the layer.

#include <string>
#include <vector>

#include "twowheel/simulation/simulator.hpp"

namespace twowheel {

// `controller` and `environment` are the run's own (cloned and reset by simulate()),
// `signal_names` the controller's.
SimulationLog simulate_compliant(const PlantParams& plant, Controller& controller,
                                 Environment& environment, const SimulationOptions& options,
                                 const FloorProfile& floor, std::vector<std::string> signal_names,
                                 const ProgressCallback& progress, const InterruptCheck& interrupt);

}  // namespace twowheel
