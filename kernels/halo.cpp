#include "kernels/halo.hpp"

namespace cloglb::kernels {

namespace {

// Calls fn(i, cell) for the face's cells, the transverse axis of the smaller stride fastest (x
// for the y and z faces: a face of a plane's stride apart would miss the cache at every cell).
template <class Fn>
void for_face_layer(const std::int64_t n[3], int axis, std::int64_t layer, Fn&& fn) {
  const std::int64_t p[3] = {n[0] + 2, n[1] + 2, n[2] + 2};
  const std::int64_t stride[3] = {1, p[0], p[0] * p[1]};
  const int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
  const int a1 = t1 < t2 ? t1 : t2, a2 = t1 < t2 ? t2 : t1;
  const std::int64_t base = layer * stride[axis];
#pragma omp parallel for schedule(static) if (p[a1] * p[a2] > 4096)
  for (std::int64_t j = 0; j < p[a2]; ++j)
    for (std::int64_t i = 0; i < p[a1]; ++i)
      fn(j * p[a1] + i, base + i * stride[a1] + j * stride[a2]);
}

}  // namespace

template <class T>
void pack_face_layer(const T* g, const std::int64_t n[3], int axis, std::int64_t layer,
                     const int* qs, int nq, T* buf) {
  const std::int64_t ncell = (n[0] + 2) * (n[1] + 2) * (n[2] + 2);
  const std::int64_t face = face_layer_cells(n, axis);
  for (int s = 0; s < nq; ++s) {
    const T* gq = g + qs[s] * ncell;
    T* out = buf + s * face;
    for_face_layer(n, axis, layer, [&](std::int64_t at, std::int64_t cell) { out[at] = gq[cell]; });
  }
}

template <class T>
void unpack_face_layer(T* g, const std::int64_t n[3], int axis, std::int64_t layer, const int* qs,
                       int nq, const T* buf) {
  const std::int64_t ncell = (n[0] + 2) * (n[1] + 2) * (n[2] + 2);
  const std::int64_t face = face_layer_cells(n, axis);
  for (int s = 0; s < nq; ++s) {
    T* gq = g + qs[s] * ncell;
    const T* in = buf + s * face;
    for_face_layer(n, axis, layer, [&](std::int64_t at, std::int64_t cell) { gq[cell] = in[at]; });
  }
}

template void pack_face_layer<double>(const double*, const std::int64_t*, int, std::int64_t,
                                      const int*, int, double*);
template void pack_face_layer<float>(const float*, const std::int64_t*, int, std::int64_t,
                                     const int*, int, float*);
template void pack_face_layer<std::uint8_t>(const std::uint8_t*, const std::int64_t*, int,
                                            std::int64_t, const int*, int, std::uint8_t*);
template void unpack_face_layer<double>(double*, const std::int64_t*, int, std::int64_t, const int*,
                                        int, const double*);
template void unpack_face_layer<float>(float*, const std::int64_t*, int, std::int64_t, const int*,
                                       int, const float*);
template void unpack_face_layer<std::uint8_t>(std::uint8_t*, const std::int64_t*, int, std::int64_t,
                                              const int*, int, const std::uint8_t*);

}  // namespace cloglb::kernels
