#include "lbm/halo.hpp"

#include <chrono>

#include "kernels/d3q19.hpp"
#include "kernels/halo.hpp"

namespace cloglb::lbm {

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The populations with c_axis == sign, in ascending q.
std::vector<int> populations_crossing(int axis, int sign) {
  std::vector<int> qs;
  for (int q = 1; q < d3q19::Q; ++q) {
    const int c = axis == 0 ? d3q19::cx[q] : (axis == 1 ? d3q19::cy[q] : d3q19::cz[q]);
    if (c == sign) qs.push_back(q);
  }
  return qs;
}

}  // namespace

FluidHalo::FluidHalo(parallel::Comm comm, const parallel::Block& block, const PaddedGrid& grid)
    : comm_(comm), block_(block) {
  for (int a = 0; a < 3; ++a) {
    n_[a] = grid.n[a];
    crossing_[a][0] = populations_crossing(a, -1);
    crossing_[a][1] = populations_crossing(a, +1);
  }
}

std::int64_t FluidHalo::layer_index(Layer l, int axis) const {
  switch (l) {
    case Layer::ghost_low:
      return 0;
    case Layer::first:
      return 1;
    case Layer::last:
      return n_[axis];
    case Layer::ghost_high:
      return n_[axis] + 1;
  }
  return 0;
}

// Toward the neighbour above (tag 2 axis) and toward the one below (tag 2 axis + 1): this block
// sends each transfer to the neighbour it moves toward and receives it from the opposite one.
template <class T>
void FluidHalo::exchange_axis(T* g, int axis, const HaloPattern& pattern,
                              bool one_component) const {
  const double started = now_seconds();
  const std::int64_t face = kernels::face_layer_cells(n_, axis);
  const HaloPattern::Transfer* transfers[2] = {&pattern.toward_high, &pattern.toward_low};
  parallel::Comm::Send sends[2];
  parallel::Comm::Receive receives[2];
  int nsend = 0, nreceive = 0;
  static const std::vector<int> kFlags{0};
  const std::vector<int>* qs[2];
  for (int t = 0; t < 2; ++t) {
    qs[t] = one_component ? &kFlags : &crossing_[axis][transfers[t]->sign > 0 ? 1 : 0];
    const std::size_t bytes = qs[t]->size() * std::size_t(face) * sizeof(T);
    const int to = block_.neighbour[2 * axis + (t == 0 ? 1 : 0)];
    const int from = block_.neighbour[2 * axis + (t == 0 ? 0 : 1)];
    const int tag = 2 * axis + t;
    if (to >= 0) {
      send_[t].resize(bytes);
      T* buf = reinterpret_cast<T*>(send_[t].data());
      kernels::pack_face_layer(g, n_, axis, layer_index(transfers[t]->from, axis), qs[t]->data(),
                               int(qs[t]->size()), buf);
      sends[nsend++] = {to, tag, buf, bytes};
      if (to != comm_.rank()) bytes_sent_ += std::int64_t(bytes);
    }
    if (from >= 0) {
      receive_[t].resize(bytes);
      receives[nreceive++] = {from, tag, receive_[t].data(), bytes};
    }
  }
  const double packed = now_seconds();
  comm_.exchange({sends, std::size_t(nsend)}, {receives, std::size_t(nreceive)});
  const double arrived = now_seconds();
  for (int t = 0; t < 2; ++t) {
    if (block_.neighbour[2 * axis + (t == 0 ? 0 : 1)] < 0) continue;
    kernels::unpack_face_layer(g, n_, axis, layer_index(transfers[t]->to, axis), qs[t]->data(),
                               int(qs[t]->size()), reinterpret_cast<const T*>(receive_[t].data()));
  }
  copy_seconds_ += (packed - started) + (now_seconds() - arrived);
}

void FluidHalo::exchange(double* g, const HaloPattern& pattern) const {
  const double start = now_seconds();
  for (int a = 0; a < 3; ++a)
    if (exchanges(a)) exchange_axis(g, a, pattern, false);
  seconds_ += now_seconds() - start;
}

void FluidHalo::exchange(float* g, const HaloPattern& pattern) const {
  const double start = now_seconds();
  for (int a = 0; a < 3; ++a)
    if (exchanges(a)) exchange_axis(g, a, pattern, false);
  seconds_ += now_seconds() - start;
}

void FluidHalo::exchange_flags(std::uint8_t* flags) const {
  for (int a = 0; a < 3; ++a)
    if (exchanges(a)) exchange_axis(flags, a, kPullHalo, true);
}

}  // namespace cloglb::lbm
