#pragma once
// Doubles per SIMD register, the width the vector kernels compute in: 8 with AVX-512 (32
// registers), 4 otherwise (AVX2: 16 registers). One constant, so the sweep and the arithmetic
// probe that its roofline is read against use the same vectors.

namespace cloglb::kernels {

#if defined(__AVX512F__)
inline constexpr int kVectorDoubles = 8;
inline constexpr int kVectorRegisters = 32;
#else
inline constexpr int kVectorDoubles = 4;
inline constexpr int kVectorRegisters = 16;
#endif

}  // namespace cloglb::kernels
