#include "triad.hpp"

namespace cloglb::kernels {

void triad(double* __restrict a, const double* __restrict b, const double* __restrict c, double s,
           std::int64_t n) {
#pragma omp parallel for simd schedule(static)
  for (std::int64_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

}  // namespace cloglb::kernels
