#include "sweep_probes.hpp"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>

#include "d3q19.hpp"
#include "segment_loop.hpp"

namespace cloglb::kernels {
namespace {

using namespace d3q19;

template <class Real>
struct Stream {
  template <bool, bool>
  struct Fn {
    static void run(const SweepArrays<Real>& a, const Segment& s) {
      // q outermost, as in the sweep, the 19 streams are read and written together per block
      constexpr int kBlock = 8;
      for (std::int32_t k = 0; k < s.count; k += kBlock) {
        const int n = s.count - k < kBlock ? s.count - k : kBlock;
#pragma GCC unroll 19
        for (int q = 0; q < Q; ++q) {
          const std::int64_t at = q * a.ncell + s.first + k;
          const Real* src = a.f_src + at - offset(q, a.sx, a.sxy);
          Real* dst = a.f_dst + at;
          // the vector sweep's prefetch (stream_collide_trt.cpp), so that the two differ only in
          // the arithmetic
          __builtin_prefetch(reinterpret_cast<const char*>(src) + 256, 0, 3);
          __builtin_prefetch(reinterpret_cast<char*>(dst) + 256, 1, 3);
          for (int l = 0; l < n; ++l) dst[l] = src[l];
        }
      }
    }
  };
};

struct StreamNontemporal {
  template <bool, bool>
  struct Fn {
    static void run(const SweepArrays<double>& a, const Segment& s) {
      constexpr int kBlock = 8;
      std::int64_t pull[Q];
      for (int q = 0; q < Q; ++q) pull[q] = offset(q, a.sx, a.sxy);
      const std::int64_t end = s.first + s.count;
      for (std::int64_t x = s.first; x < end;) {
        // a block is whole-line for population 0 from the next line start on; the others share
        // its phase when the population stride is a multiple of 8, and are checked each
        const std::int64_t line_at =
            x + ((64 - (reinterpret_cast<std::uintptr_t>(a.f_dst + x) & 63)) & 63) / 8;
        const std::int64_t n = line_at > x ? std::min(line_at, end) - x : std::min<std::int64_t>(kBlock, end - x);
#pragma GCC unroll 19
        for (int q = 0; q < Q; ++q) {
          const std::int64_t at = q * a.ncell + x;
          const double* src = a.f_src + at - pull[q];
          double* dst = a.f_dst + at;
          __builtin_prefetch(reinterpret_cast<const char*>(src) + 256, 0, 3);
#if defined(__AVX512F__)
          if (n == kBlock && (reinterpret_cast<std::uintptr_t>(dst) & 63) == 0) {
            _mm512_stream_pd(dst, _mm512_loadu_pd(src));
            continue;
          }
#endif
          for (std::int64_t l = 0; l < n; ++l) dst[l] = src[l];
        }
        x += n;
      }
    }
  };
};

struct SwapInPlace {
  template <bool, bool>
  struct Fn {
    static void run(const SweepArrays<double>& a, const Segment& s) {
      constexpr int kBlock = 8;
      for (std::int32_t k = 0; k < s.count; k += kBlock) {
        const int n = s.count - k < kBlock ? s.count - k : kBlock;
        double* const f = a.f_dst + s.first + k;
#pragma GCC unroll 9
        for (int q = 1; q < Q; q += 2) {  // q + 1 is the opposite of q
          double* const fq = f + q * a.ncell;
          double* const fp = f + (q + 1) * a.ncell;
          __builtin_prefetch(reinterpret_cast<char*>(fq) + 256, 1, 3);
          __builtin_prefetch(reinterpret_cast<char*>(fp) + 256, 1, 3);
          for (int l = 0; l < n; ++l) {
            const double t = fq[l];
            fq[l] = fp[l];
            fp[l] = t;
          }
        }
        double* const f0 = f;  // the rest population is read and written back as well
        __builtin_prefetch(reinterpret_cast<char*>(f0) + 256, 1, 3);
        for (int l = 0; l < n; ++l) f0[l] = f0[l] * 1.0;
      }
    }
  };
};

}  // namespace

void swap_in_place(const SweepArrays<double>& a) { for_all_segments<SwapInPlace::Fn>(a); }

void stream_only_nontemporal(const SweepArrays<double>& a) {
  for_all_segments<StreamNontemporal::Fn>(a);
  _mm_sfence();
}

template <class Real>
void stream_only(const SweepArrays<Real>& a) {
  for_all_segments<Stream<Real>::template Fn>(a);
}

template void stream_only<double>(const SweepArrays<double>&);
template void stream_only<float>(const SweepArrays<float>&);

}  // namespace cloglb::kernels
