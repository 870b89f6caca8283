#pragma once
// A Cartesian decomposition of the fluid grid into blocks, one per rank, ranks numbered x-fastest
// over the blocks. Each block holds its interior cells and a one-cell ghost layer, which the halo
// exchange fills from the neighbour across each face (the periodic wrap is the case where the
// neighbour is the block itself). The particles take the same blocks, so the coupling needs no
// messages of its own.
#include <array>
#include <string>

namespace cloglb::parallel {

// This rank's part of the grid. The default is the whole grid on one rank.
struct Block {
  std::array<int, 3> offset{0, 0, 0};  // global index of the first interior cell
  std::array<int, 3> cells{0, 0, 0};   // interior cells; 0 on every axis: the whole grid
  // The rank across each face (x_min, x_max, y_min, y_max, z_min, z_max), or -1 where the face
  // is the domain's own non-periodic face (a wall, an inlet, an outlet).
  std::array<int, 6> neighbour{-1, -1, -1, -1, -1, -1};
  bool whole() const { return cells[0] == 0 && cells[1] == 0 && cells[2] == 0; }
  bool at_domain_face(int face) const { return neighbour[face] < 0; }
};

struct Decomposition {
  std::array<int, 3> cells{1, 1, 1};   // the global grid
  std::array<int, 3> blocks{1, 1, 1};  // blocks along each axis
  std::array<bool, 3> periodic{false, false, false};

  int ranks() const { return blocks[0] * blocks[1] * blocks[2]; }
  int rank_of(std::array<int, 3> index) const {
    return index[0] + blocks[0] * (index[1] + blocks[1] * index[2]);
  }
  std::array<int, 3> index_of(int rank) const {
    return {rank % blocks[0], (rank / blocks[0]) % blocks[1], rank / (blocks[0] * blocks[1])};
  }
  // Along an axis the cells split as evenly as they can: the first cells % blocks blocks hold
  // one cell more.
  int first_cell(int axis, int index) const;
  Block block(int rank) const;
};

// The blocks for `ranks` ranks over a grid of `cells`: the factorisation bx by bz = ranks (no
// more blocks along an axis than cells) whose cuts cross the fewest cell faces, so the halo is
// smallest; among equal ones the most blocks along x. Throws std::invalid_argument when no
// factorisation fits the grid.
std::array<int, 3> choose_blocks(int ranks, std::array<int, 3> cells);
// Checks blocks a user named: their product must be the rank count and none may exceed the cells
// along its axis; the message says which.
void check_blocks(std::array<int, 3> blocks, int ranks, std::array<int, 3> cells);
std::string to_string(std::array<int, 3> blocks);

}  // namespace cloglb::parallel
