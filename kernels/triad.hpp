#pragma once
// Bandwidth references for the LBM roofline.
#include <cstdint>

namespace cloglb::kernels {

// STREAM triad a = b + s c (McCalpin 1995). Its store misses the cache, so the memory moves
// 32 bytes per element (b, c read; a read for ownership, then written back), not STREAM's 24.
void triad(double* a, const double* b, const double* c, double s, std::int64_t n);

// a = b with non-temporal stores where the CPU has them (x86 AVX or SSE2; plain stores
// otherwise, see copy_is_nontemporal): 16 bytes per element with no write-allocate, the most a
// sweep that reads every byte once and writes every byte once can move. a and b must be 32-byte
// aligned and n a multiple of 4.
void copy_nontemporal(double* a, const double* b, std::int64_t n);
bool copy_is_nontemporal();

}  // namespace cloglb::kernels

namespace cloglb::kernels {

// Throughput probe of the vector arithmetic the sweep uses: `iterations` rounds of 8 independent
// multiply-adds and 8 independent additions on vectors of 8 doubles (16 vector operations per
// round, no memory traffic). Returns a value that depends on every result, so nothing is elided.
double vector_arithmetic(std::int64_t iterations);
inline constexpr int kVectorArithmeticOpsPerRound = 16;

}  // namespace cloglb::kernels
