#pragma once
// Bytes per cell and per particle of the parts a case switches on , printed by `run` at
// its start (the fluid counted from its arrays) and estimated by `check` (from the same element
// sizes, before anything is allocated).
#include <ostream>
#include <vector>

#include "core/memory.hpp"
#include "io/case.hpp"

namespace cloglb::sim {

// The parts the case switches on, with the fluid's bytes per cell given (measured or estimated).
std::vector<MemoryUse> case_memory(const io::Case& c, const MemoryUse& fluid, double dx,
                                   int threads);
// The fluid's bytes per cell before it exists: populations, flags, moments, force field.
MemoryUse estimated_fluid_memory(const io::Case& c);

// One line per part: bytes per cell and per particle, and the total for `cells` padded cells
// and `particles` particles (with `pairs_per_particle` neighbour pairs each).
// Cells of the case's grid with its ghost layer, as the fluid allocates them.
inline double padded_cells(const io::Case& c) {
  return double(c.domain.cells[0] + 2) * (c.domain.cells[1] + 2) * (c.domain.cells[2] + 2);
}

void print_memory(std::ostream& os, const std::vector<MemoryUse>& parts, double cells,
                  double particles, double pairs_per_particle = 3);
double total_bytes(const std::vector<MemoryUse>& parts, double cells, double particles,
                   double pairs_per_particle = 3);

}  // namespace cloglb::sim
