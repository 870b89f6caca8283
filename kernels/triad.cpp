#include "triad.hpp"

#if defined(__AVX__) || defined(__SSE2__)
#include <immintrin.h>
#endif

namespace cloglb::kernels {

void triad(double* __restrict a, const double* __restrict b, const double* __restrict c, double s,
           std::int64_t n) {
#pragma omp parallel for simd schedule(static)
  for (std::int64_t i = 0; i < n; ++i) a[i] = b[i] + s * c[i];
}

bool copy_is_nontemporal() {
#if defined(__AVX__) || defined(__SSE2__)
  return true;
#else
  return false;
#endif
}

void copy_nontemporal(double* __restrict a, const double* __restrict b, std::int64_t n) {
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; i += 4) {
#if defined(__AVX__)
      _mm256_stream_pd(a + i, _mm256_load_pd(b + i));
#elif defined(__SSE2__)
      _mm_stream_pd(a + i, _mm_load_pd(b + i));
      _mm_stream_pd(a + i + 2, _mm_load_pd(b + i + 2));
#else
      for (int k = 0; k < 4; ++k) a[i + k] = b[i + k];
#endif
    }
#if defined(__AVX__) || defined(__SSE2__)
    _mm_sfence();
#endif
  }
}

}  // namespace cloglb::kernels

namespace cloglb::kernels {

double vector_arithmetic(std::int64_t iterations) {
  typedef double Vec __attribute__((vector_size(kVectorDoubles * sizeof(double))));
  constexpr int chains = kVectorArithmeticChains;
  Vec mul[chains], add[chains];
  for (int i = 0; i < chains; ++i) mul[i] = add[i] = Vec{} + (1.0 + 1e-3 * i);
  const Vec m = Vec{} + 0.999999, c = Vec{} + 1e-7;
  for (std::int64_t k = 0; k < iterations; ++k) {
#pragma GCC unroll 8
    for (int i = 0; i < chains; ++i) {
      mul[i] = mul[i] * m + c;
      add[i] = add[i] + c;
    }
  }
  double sum = 0;
  for (int i = 0; i < chains; ++i)
    for (int l = 0; l < kVectorDoubles; ++l) sum += mul[i][l] + add[i][l];
  return sum;
}

double vector_additions(std::int64_t iterations) {
  typedef double Vec __attribute__((vector_size(kVectorDoubles * sizeof(double))));
  constexpr int chains = kVectorAdditionChains;
  Vec add[chains];
  for (int i = 0; i < chains; ++i) add[i] = Vec{} + (1.0 + 1e-3 * i);
  const Vec c = Vec{} + 1e-7;
  for (std::int64_t k = 0; k < iterations; ++k) {
#pragma GCC unroll 16
    for (int i = 0; i < chains; ++i) add[i] = add[i] + c;
  }
  double sum = 0;
  for (int i = 0; i < chains; ++i)
    for (int l = 0; l < kVectorDoubles; ++l) sum += add[i][l];
  return sum;
}

}  // namespace cloglb::kernels
