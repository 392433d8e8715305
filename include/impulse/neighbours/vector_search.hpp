#pragma once
// The neighbour list's two sweeps (neighbour_list.hpp) on SIMD lanes, one candidate per lane
// (src/neighbours/vector_search.cpp; compiled for the pair passes' instruction sets, so it runs on
// the set and lanes that fluid::vector::instruction_set() and lanes() name). In cell order the candidates of one run of
// cells are consecutive particles, so their coordinates, copied once per build into one array per axis, load as whole
// vectors with no gather. The distance test gives a mask of lanes: the first sweep counts its bits, the second packs
// the kept candidates' indices to the front (a lane permutation indexed by the mask) and stores them. The candidates
// are those of the scalar sweeps, visited in the same order and tested with the same arithmetic (the file is compiled
// without fused multiply-adds), so the lists are the scalar sweeps' entry for entry.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/neighbours/cell_grid.hpp"

namespace impulse::neighbours {

// What both sweeps read: particles in cell order, the first particle of every cell (and the end),
// and the reach squared; `periodic` is null in open space.
template <int Dim>
struct CandidateRuns {
  const CellGrid<Dim>& grid;
  std::span<const std::uint32_t> cell_start;
  std::span<const Vec<Dim>> position;
  const boundaries::PeriodicSpace<Dim>* periodic = nullptr;
  double reach2 = 0.0;
};

// Builds the lists: offset (n + 1 entries, particle i's list is index[offset[i], offset[i + 1]))
// and index, every other particle within reach in candidate order. Returns false, writing
// nothing, where the CPU runs no vector instruction set (the scalar sweeps run then).
bool vector_lists(const CandidateRuns<2>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index);
bool vector_lists(const CandidateRuns<3>& runs, std::vector<std::size_t>& offset, std::vector<std::uint32_t>& index);

}  // namespace impulse::neighbours
