#include "moments.hpp"

#include "d3q19.hpp"

namespace cloglb::kernels {

using namespace d3q19;

template <class Real>
void pull_moments(const Real* g, std::int64_t ncell, std::int64_t sx, std::int64_t sxy,
                  const std::int64_t* cells, std::int64_t n, double* rho, double* const j[3]) {
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::int64_t x = cells[k];
    double r = 1.0, jx = 0, jy = 0, jz = 0;  // sum_q w_q = 1, sum_q w_q c_q = 0
    for (int q = 0; q < Q; ++q) {
      const double f = static_cast<double>(g[q * ncell + x - offset(q, sx, sxy)]);
      r += f;
      jx += f * cx[q];
      jy += f * cy[q];
      jz += f * cz[q];
    }
    rho[k] = r;
    j[0][k] = jx;
    j[1][k] = jy;
    j[2][k] = jz;
  }
}

template void pull_moments<double>(const double*, std::int64_t, std::int64_t, std::int64_t,
                                   const std::int64_t*, std::int64_t, double*, double* const[3]);
template void pull_moments<float>(const float*, std::int64_t, std::int64_t, std::int64_t,
                                  const std::int64_t*, std::int64_t, double*, double* const[3]);

}  // namespace cloglb::kernels
