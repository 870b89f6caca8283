#include "sweep_probes.hpp"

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

}  // namespace

template <class Real>
void stream_only(const SweepArrays<Real>& a) {
  for_all_segments<Stream<Real>::template Fn>(a);
}

template void stream_only<double>(const SweepArrays<double>&);
template void stream_only<float>(const SweepArrays<float>&);

}  // namespace cloglb::kernels
