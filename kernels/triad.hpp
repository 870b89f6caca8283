#pragma once
// Bandwidth references for the LBM roofline.
#include <cstdint>

#include "vector_width.hpp"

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

// Throughput probe of the vector arithmetic the sweep uses: `iterations` rounds of independent
// multiply-add and addition chains on the sweep's vectors (kVectorDoubles doubles; no memory
// traffic). The chains and their two constants fit the registers: with more, the compiler spills
// them to the stack and the probe measures loads and stores (8 + 8 chains of AVX-512 width on
// AVX2 ran at an eighth of the sweep's own rate). Returns a value that depends on every result, so
// nothing is elided.
inline constexpr int kVectorArithmeticChains = kVectorRegisters == 32 ? 8 : 6;
inline constexpr int kVectorArithmeticOpsPerRound = 2 * kVectorArithmeticChains;
double vector_arithmetic(std::int64_t iterations);

// The same for additions alone (kVectorAdditionChains independent chains a round): some cores
// (AMD Zen) add on two pipes and multiply on two others, so a kernel with twice as many additions
// as products is bound by the adders, at half the mixed rate.
inline constexpr int kVectorAdditionChains = kVectorRegisters == 32 ? 16 : 12;
double vector_additions(std::int64_t iterations);

}  // namespace cloglb::kernels
