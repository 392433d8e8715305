#include "impulse/checkpoint_file.hpp"

#include <filesystem>
#include <fstream>

#include "impulse/errors.hpp"

namespace impulse {

template <int Dim>
void write_checkpoint_file(Simulation<Dim>& simulation, const std::string& path) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    simulation.save_checkpoint(out);
    out.flush();
    if (!out) throw SimulationError("cannot write the checkpoint " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

template <int Dim>
void read_checkpoint_file(Simulation<Dim>& simulation, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the checkpoint file");
  simulation.load_checkpoint(in, path);
}

template void write_checkpoint_file<2>(Simulation<2>&, const std::string&);
template void read_checkpoint_file<2>(Simulation<2>&, const std::string&);
template void write_checkpoint_file<3>(Simulation<3>&, const std::string&);
template void read_checkpoint_file<3>(Simulation<3>&, const std::string&);

}  // namespace impulse
