#pragma once
// The halo of a padded block: one face layer of some populations, packed into a buffer to cross
// a block edge and unpacked into the layer where the neighbour's sweep reads it. Each covers the
// whole padded face, ghost rows included, so that exchanging x, then y, then z also fills the
// edges and corners (what a diagonal population crosses). The periodic wrap of one block is the
// same copy with the block as its own neighbour.
#include <cstdint>

namespace cloglb::kernels {

// Cells of a padded face across `axis` of a block with n[3] interior cells.
inline std::int64_t face_layer_cells(const std::int64_t n[3], int axis) {
  return (n[(axis + 1) % 3] + 2) * (n[(axis + 2) % 3] + 2);
}

// buf[i * face + c] = g[qs[i] * ncell + cell c of layer `layer`] (layer 0 .. n[axis] + 1), for
// the nq populations qs; `g` holds components of ncell values each (one for the cell flags).
template <class T>
void pack_face_layer(const T* g, const std::int64_t n[3], int axis, std::int64_t layer,
                     const int* qs, int nq, T* buf);
// The reverse: the layer's slots of the populations qs from buf.
template <class T>
void unpack_face_layer(T* g, const std::int64_t n[3], int axis, std::int64_t layer, const int* qs,
                       int nq, const T* buf);

}  // namespace cloglb::kernels
