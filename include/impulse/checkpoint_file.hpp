#pragma once
// Checkpoint files: Simulation::save_checkpoint and load_checkpoint (src/checkpoint.cpp, which
// states the format) on a path.
#include <string>

#include "impulse/simulation.hpp"

namespace impulse {

// Written to `path`.tmp, then renamed onto `path`: a checkpoint on disk is always complete.
// SimulationError if the disk refuses it.
template <int Dim>
void write_checkpoint_file(Simulation<Dim>& simulation, const std::string& path);

// InputError naming `path` if it cannot be opened or is not a checkpoint of this scene.
template <int Dim>
void read_checkpoint_file(Simulation<Dim>& simulation, const std::string& path);

extern template void write_checkpoint_file<2>(Simulation<2>&, const std::string&);
extern template void read_checkpoint_file<2>(Simulation<2>&, const std::string&);
extern template void write_checkpoint_file<3>(Simulation<3>&, const std::string&);
extern template void read_checkpoint_file<3>(Simulation<3>&, const std::string&);

}  // namespace impulse
