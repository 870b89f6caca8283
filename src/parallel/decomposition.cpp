#include "parallel/decomposition.hpp"

#include <limits>
#include <stdexcept>

namespace cloglb::parallel {

int Decomposition::first_cell(int axis, int index) const {
  const int n = cells[axis], b = blocks[axis];
  const int base = n / b, extra = n % b;
  return index * base + (index < extra ? index : extra);
}

Block Decomposition::block(int rank) const {
  const std::array<int, 3> at = index_of(rank);
  Block out;
  for (int a = 0; a < 3; ++a) {
    out.offset[a] = first_cell(a, at[a]);
    out.cells[a] = first_cell(a, at[a] + 1) - out.offset[a];
    for (int side = 0; side < 2; ++side) {
      std::array<int, 3> other = at;
      other[a] += side == 0 ? -1 : 1;
      if (other[a] < 0 || other[a] >= blocks[a]) {
        if (!periodic[a]) continue;  // the domain's own face
        other[a] = (other[a] + blocks[a]) % blocks[a];
      }
      out.neighbour[2 * a + side] = rank_of(other);
    }
  }
  return out;
}

std::string to_string(std::array<int, 3> b) {
  return std::to_string(b[0]) + " x " + std::to_string(b[1]) + " x " + std::to_string(b[2]);
}

void check_blocks(std::array<int, 3> blocks, int ranks, std::array<int, 3> cells) {
  const char* axis = "xyz";
  for (int a = 0; a < 3; ++a)
    if (blocks[a] < 1 || blocks[a] > cells[a])
      throw std::invalid_argument("blocks " + to_string(blocks) + ": along " +
                                  std::string(1, axis[a]) + " they must number 1 to the " +
                                  std::to_string(cells[a]) + " cells of the grid");
  if (blocks[0] * blocks[1] * blocks[2] != ranks)
    throw std::invalid_argument("blocks " + to_string(blocks) + " make " +
                                std::to_string(blocks[0] * blocks[1] * blocks[2]) + " blocks for " +
                                std::to_string(ranks) +
                                " ranks; their product must equal the rank count");
}

std::array<int, 3> choose_blocks(int ranks, std::array<int, 3> cells) {
  if (ranks < 1) throw std::invalid_argument("the rank count must be at least 1");
  std::array<int, 3> best{0, 0, 0};
  double best_cut = std::numeric_limits<double>::infinity();
  for (int bx = ranks; bx >= 1; --bx) {
    if (ranks % bx != 0 || bx > cells[0]) continue;
    for (int by = ranks / bx; by >= 1; --by) {
      if ((ranks / bx) % by != 0 || by > cells[1]) continue;
      const int bz = ranks / bx / by;
      if (bz > cells[2]) continue;
      const double nx = cells[0], ny = cells[1], nz = cells[2];
      const double cut = (bx - 1) * ny * nz + (by - 1) * nx * nz + (bz - 1) * nx * ny;
      if (cut < best_cut) best_cut = cut, best = {bx, by, bz};
    }
  }
  if (best_cut == std::numeric_limits<double>::infinity())
    throw std::invalid_argument(std::to_string(ranks) + " ranks cannot split a grid of " +
                                to_string(cells) + " cells into one block each");
  return best;
}

}  // namespace cloglb::parallel
