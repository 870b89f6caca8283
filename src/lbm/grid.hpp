#pragma once
// The fluid grid: nx*ny*nz interior cells padded by one ghost layer on each side (the ghost layer
// is where periodic images, walls of the box and inlet/outlet states live; it is also the halo a
// block of a distributed grid exchanges, lbm/halo.hpp). Linear index is x-fastest.
#include <array>
#include <cstdint>

namespace cloglb::lbm {

struct PaddedGrid {
  std::array<int, 3> n{};  // interior cells along x, y, z
  std::int64_t sx = 0;     // stride along y (= nx + 2)
  std::int64_t sxy = 0;    // stride along z
  std::int64_t ncell = 0;  // cells including ghosts

  PaddedGrid() = default;
  explicit PaddedGrid(std::array<int, 3> cells)
      : n(cells),
        sx(cells[0] + 2),
        sxy(std::int64_t(cells[0] + 2) * (cells[1] + 2)),
        ncell(sxy * (cells[2] + 2)) {}

  // Index of padded coordinates (0 .. n+1 on each axis).
  std::int64_t padded(int i, int j, int k) const { return i + sx * j + sxy * k; }
  // Index of interior coordinates (0 .. n-1 on each axis).
  std::int64_t interior(int i, int j, int k) const { return padded(i + 1, j + 1, k + 1); }
  std::int64_t interior_cells() const { return std::int64_t(n[0]) * n[1] * n[2]; }
  std::array<int, 3> coords(std::int64_t idx) const {
    return {int(idx % sx), int((idx / sx) % (n[1] + 2)), int(idx / sxy)};
  }
};

}  // namespace cloglb::lbm
