#pragma once
// simulate()'s loop for SimulationOptions::contact.compliant (compliant_simulation.cpp): called
// by simulate() after it has validated the plant and the options. Private to the layer.

#include "twowheel/simulation/simulator.hpp"

namespace twowheel {

SimulationLog simulate_compliant(const PlantParams& plant, Controller& controller,
                                 const Environment& environment, const SimulationOptions& options,
                                 const FloorProfile& floor, const ProgressCallback& progress,
                                 const InterruptCheck& interrupt);

}  // namespace twowheel
