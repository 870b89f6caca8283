#include "geometry/voxelize.hpp"

namespace cloglb::geometry {

std::vector<std::uint8_t> voxelize(const Geometry& g, std::array<int, 3> cells, double dx,
                                   std::array<int, 3> first) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(cells[0]) * cells[1] * cells[2], 0);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cells[2]; ++k)
    for (int j = 0; j < cells[1]; ++j)
      for (int i = 0; i < cells[0]; ++i) {
        const Vec3 centre((first[0] + i + 0.5) * dx, (first[1] + j + 0.5) * dx,
                          (first[2] + k + 0.5) * dx);
        mask[(std::size_t(k) * cells[1] + j) * cells[0] + i] = g.inside(centre) ? 1 : 0;
      }
  return mask;
}

}  // namespace cloglb::geometry
