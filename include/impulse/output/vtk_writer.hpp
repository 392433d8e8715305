#pragma once
// ParaView output: one VTK XML PolyData file (.vtp, binary appended, compressed) per
// output time and particle kind, with one vertex cell per point so ParaView draws the points
// on Apply, and a .pvd collection per kind that opens the whole run as a time series.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "impulse/particles.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::output {

// Writes the particles of one kind; `fields` picks the point data arrays among the registry's
// written fields (particles.hpp). `vorticity` (one value per particle, s^-1) is written when the
// fields ask for it.
// With `ids`, only the particles whose id lies in [first, end) (one body's).
struct IdRange {
  std::int64_t first = 0;
  std::int64_t end = std::numeric_limits<std::int64_t>::max();
};
// The file holds one <Piece> per `particles_per_piece` entries of the particle arrays (VTK's
// reader and ParaView join them): a frame never copies every particle at once.
template <int Dim>
void write_particles_vtp(const std::string& path, const ParticleSet<Dim>& particles, Kind kind,
                         const OutputSettings<Dim>& fields, std::span<const double> vorticity = {}, IdRange ids = {},
                         std::size_t particles_per_piece = 200000);
extern template void write_particles_vtp<2>(const std::string&, const ParticleSet<2>&, Kind, const OutputSettings<2>&,
                                            std::span<const double>, IdRange, std::size_t);
extern template void write_particles_vtp<3>(const std::string&, const ParticleSet<3>&, Kind, const OutputSettings<3>&,
                                            std::span<const double>, IdRange, std::size_t);

// A closed outline (a 2D body's surface) as one polyline cell.
void write_outline_vtp(const std::string& path, std::span<const Vec<2>> outline,
                       Compression compression = Compression::lz4);
// A closed surface (a 3D body's) as triangle cells over its vertices.
void write_surface_vtp(const std::string& path, std::span<const Vec<3>> vertices,
                       std::span<const std::array<int, 3>> triangles, Compression compression = Compression::lz4);

// Fields on a regular grid of nodes x = origin + (i, j[, k]) spacing, i < nodes[0], j < nodes[1]
// (k < nodes[2]), as VTK image data (.vti, point data, node (i, j, k) at index
// i + nodes[0] (j + nodes[1] k)); one layer in z in 2D.
struct GridField {
  std::string name;
  std::span<const double> values;
};
template <int Dim>
void write_grid_vti(const std::string& path, const Vec<Dim>& origin, double spacing, const std::array<int, Dim>& nodes,
                    std::span<const GridField> fields, Compression compression = Compression::lz4);

// A .pvd time collection, rewritten after every added frame so an interrupted run stays readable.
// Resumed after a restart at time t, it keeps the frames up to t of the file already there.
class PvdCollection {
 public:
  explicit PvdCollection(std::string path, std::optional<double> resume_at = {});
  void add(double time, const std::string& file_relative_to_collection);
  std::size_t size() const { return frames_.size(); }

 private:
  std::string path_;
  std::vector<std::pair<double, std::string>> frames_;
};

}  // namespace impulse::output
