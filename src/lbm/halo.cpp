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
void FluidHalo::post_axis(T* g, int axis, const HaloPattern& pattern, bool one_component) const {
  const double started = now_seconds();
  const std::int64_t face = kernels::face_layer_cells(n_, axis);
  const HaloPattern::Transfer* transfers[2] = {&pattern.toward_high, &pattern.toward_low};
  parallel::Comm::Send sends[2];
  parallel::Comm::Receive receives[2];
  int nsend = 0, nreceive = 0;
  static const std::vector<int> kFlags{0};
  for (int t = 0; t < 2; ++t) {
    posted_qs_[t] = one_component ? &kFlags : &crossing_[axis][transfers[t]->sign > 0 ? 1 : 0];
    const std::vector<int>& qs = *posted_qs_[t];
    const std::size_t bytes = qs.size() * std::size_t(face) * sizeof(T);
    const int to = block_.neighbour[2 * axis + (t == 0 ? 1 : 0)];
    const int from = block_.neighbour[2 * axis + (t == 0 ? 0 : 1)];
    const int tag = 2 * axis + t;
    if (to >= 0) {
      send_[t].resize(bytes);
      T* buf = reinterpret_cast<T*>(send_[t].data());
      kernels::pack_face_layer(g, n_, axis, layer_index(transfers[t]->from, axis), qs.data(),
                               int(qs.size()), buf);
      sends[nsend++] = {to, tag, buf, bytes};
      if (to != comm_.rank()) bytes_sent_ += std::int64_t(bytes);
    }
    if (from >= 0) {
      receive_[t].resize(bytes);
      receives[nreceive++] = {from, tag, receive_[t].data(), bytes};
    }
  }
  posted_axis_ = axis;
  posted_layers_[0] = transfers[0]->to, posted_layers_[1] = transfers[1]->to;
  copy_seconds_ += now_seconds() - started;
  pending_ = comm_.start({sends, std::size_t(nsend)}, {receives, std::size_t(nreceive)});
}

template <class T>
void FluidHalo::complete_axis(T* g) const {
  comm_.finish(pending_);
  const double arrived = now_seconds();
  const int axis = posted_axis_;
  for (int t = 0; t < 2; ++t) {
    if (block_.neighbour[2 * axis + (t == 0 ? 0 : 1)] < 0) continue;
    const std::vector<int>& qs = *posted_qs_[t];
    kernels::unpack_face_layer(g, n_, axis, layer_index(posted_layers_[t], axis), qs.data(),
                               int(qs.size()), reinterpret_cast<const T*>(receive_[t].data()));
  }
  posted_axis_ = -1;
  copy_seconds_ += now_seconds() - arrived;
}

template <class T>
void FluidHalo::exchange_axis(T* g, int axis, const HaloPattern& pattern,
                              bool one_component) const {
  post_axis(g, axis, pattern, one_component);
  complete_axis(g);
}

template <class T>
void FluidHalo::exchange_all(T* g, const HaloPattern& pattern) const {
  const double start = now_seconds();
  for (int a = 0; a < 3; ++a)
    if (exchanges(a)) exchange_axis(g, a, pattern, false);
  seconds_ += now_seconds() - start;
}

template <class T>
void FluidHalo::begin_all(T* g, const HaloPattern& pattern) const {
  const double start = now_seconds();
  for (int a = 0; a < 3; ++a)
    if (exchanges(a)) {
      post_axis(g, a, pattern, false);
      break;
    }
  seconds_ += now_seconds() - start;
}

template <class T>
void FluidHalo::finish_all(T* g, const HaloPattern& pattern) const {
  const double start = now_seconds();
  const int first = posted_axis_;
  if (first >= 0) complete_axis(g);
  for (int a = first + 1; a < 3 && first >= 0; ++a)
    if (exchanges(a)) exchange_axis(g, a, pattern, false);
  seconds_ += now_seconds() - start;
}

void FluidHalo::progress() const {
  if (posted_axis_ >= 0) comm_.progress(pending_);
}

void FluidHalo::exchange(double* g, const HaloPattern& p) const { exchange_all(g, p); }
void FluidHalo::exchange(float* g, const HaloPattern& p) const { exchange_all(g, p); }
void FluidHalo::begin(double* g, const HaloPattern& p) const { begin_all(g, p); }
void FluidHalo::begin(float* g, const HaloPattern& p) const { begin_all(g, p); }
void FluidHalo::finish(double* g, const HaloPattern& p) const { finish_all(g, p); }
void FluidHalo::finish(float* g, const HaloPattern& p) const { finish_all(g, p); }

void FluidHalo::exchange_flags(std::uint8_t* flags) const {
  for (int a = 0; a < 3; ++a)
    if (exchanges(a)) exchange_axis(flags, a, kPullHalo, true);
}

}  // namespace cloglb::lbm
