#pragma once
// Voxelisation for the lattice: a cell is solid when its centre lies inside a solid, so surfaces
// aligned with cell faces sit exactly halfway between a fluid and a solid cell centre, where
// halfway bounce-back puts the wall.
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/primitives.hpp"

namespace cloglb::geometry {

// Solid mask over cells[0] x cells[1] x cells[2] (x fastest) of the grid's cells from `first` on
// (a block of a distributed grid); cell (i,j,k) of the grid has its centre at
// ((i + 1/2) dx, (j + 1/2) dx, (k + 1/2) dx).
std::vector<std::uint8_t> voxelize(const Geometry& g, std::array<int, 3> cells, double dx,
                                   std::array<int, 3> first = {0, 0, 0});

}  // namespace cloglb::geometry
