#pragma once
// STREAM triad a = b + s c (McCalpin 1995), the bandwidth reference for the LBM roofline.
#include <cstdint>

namespace cloglb::kernels {

void triad(double* a, const double* b, const double* c, double s, std::int64_t n);

}  // namespace cloglb::kernels
