#pragma once
// The halo exchange of a fluid block: before a sweep the ghost layer receives, from the block
// across each face, the populations the sweep reads there; the in-place (AA) sweep also sends
// back what its odd step wrote into the ghosts. Axis by axis, x then y then z, each over the
// whole padded face, so edges and corners are reached through two or three exchanges. A periodic
// axis of one block is the block exchanging with itself: the periodic wrap.
#include <array>
#include <cstdint>
#include <vector>

#include "lbm/grid.hpp"
#include "parallel/comm.hpp"
#include "parallel/decomposition.hpp"

namespace cloglb::lbm {

// A layer of a block along an axis, named by its place: what is the last interior layer of one
// block may be another length in its neighbour.
enum class Layer { ghost_low, first, last, ghost_high };
// One exchange along each axis: the populations with c_axis == sign moving toward the
// neighbour above (read from layer `from`, written to the receiver's layer `to`), and those
// moving toward the neighbour below.
struct HaloPattern {
  struct Transfer {
    int sign;
    Layer from, to;
  };
  Transfer toward_high, toward_low;
};
// The two-array pull: x pulls q from x - c_q, so the ghost below receives the images of the
// layer above with c > 0, the ghost above those of the first layer with c < 0.
inline constexpr HaloPattern kPullHalo{{+1, Layer::last, Layer::ghost_low},
                                       {-1, Layer::first, Layer::ghost_high}};
// The AA sweep before its odd step: x reads its incoming q from slot opposite(q) of x - c_q, the
// even step's results, so slot q (c < 0) of the last layer goes to the ghost below the next block.
inline constexpr HaloPattern kAaBeforeOdd{{-1, Layer::last, Layer::ghost_low},
                                          {+1, Layer::first, Layer::ghost_high}};
// The AA sweep before its even step: the odd step wrote x's outgoing q into slot q of x + c_q,
// which in a ghost belongs to the first (c > 0) or last (c < 0) layer of the next block.
inline constexpr HaloPattern kAaBeforeEven{{+1, Layer::ghost_high, Layer::first},
                                           {-1, Layer::ghost_low, Layer::last}};

class FluidHalo {
 public:
  FluidHalo() = default;
  FluidHalo(parallel::Comm comm, const parallel::Block& block, const PaddedGrid& grid);

  // Whether anything crosses the faces across `axis` (a neighbour or a periodic self).
  bool exchanges(int axis) const {
    return block_.neighbour[2 * axis] >= 0 || block_.neighbour[2 * axis + 1] >= 0;
  }
  // The populations (19 components of ncell values) by a pattern.
  void exchange(double* g, const HaloPattern& pattern) const;
  void exchange(float* g, const HaloPattern& pattern) const;
  // The same in two halves around work that touches no ghost of an exchanging face: begin()
  // packs and posts the first exchanging axis, progress() moves its messages on, finish()
  // completes it and runs the other axes (which carry its ghosts on to the edges and corners).
  void begin(double* g, const HaloPattern& pattern) const;
  void begin(float* g, const HaloPattern& pattern) const;
  void progress() const;
  void finish(double* g, const HaloPattern& pattern) const;
  void finish(float* g, const HaloPattern& pattern) const;
  // Whether a face exchanges with another rank (not only a periodic block with itself).
  bool distributed() const {
    for (int f = 0; f < 6; ++f)
      if (block_.neighbour[f] >= 0 && block_.neighbour[f] != comm_.rank()) return true;
    return false;
  }
  // Whether the cell at padded coordinates p lies in the ghost layer of an exchanging face.
  bool in_exchanged_ghost(const std::array<int, 3>& p) const {
    for (int a = 0; a < 3; ++a)
      if ((p[a] == 0 && block_.neighbour[2 * a] >= 0) ||
          (p[a] == n_[a] + 1 && block_.neighbour[2 * a + 1] >= 0))
        return true;
    return false;
  }
  // The cell types, every ghost an image of the cell it stands for.
  void exchange_flags(std::uint8_t* flags) const;

  // What the population exchanges cost so far on this rank: wall seconds (packing, the messages
  // and unpacking; the messages' part includes waiting for a neighbour still sweeping), of which
  // packing and unpacking, and bytes sent to other ranks (a periodic block's copies to itself
  // excluded).
  double seconds() const { return seconds_; }
  double copy_seconds() const { return copy_seconds_; }
  std::int64_t bytes_sent() const { return bytes_sent_; }

 private:
  template <class T>
  void post_axis(T* g, int axis, const HaloPattern& pattern, bool one_component) const;
  template <class T>
  void complete_axis(T* g) const;
  template <class T>
  void exchange_axis(T* g, int axis, const HaloPattern& pattern, bool one_component) const;
  template <class T>
  void exchange_all(T* g, const HaloPattern& pattern) const;
  template <class T>
  void begin_all(T* g, const HaloPattern& pattern) const;
  template <class T>
  void finish_all(T* g, const HaloPattern& pattern) const;
  std::int64_t layer_index(Layer l, int axis) const;

  parallel::Comm comm_ = parallel::Comm::self();
  parallel::Block block_;
  std::int64_t n_[3] = {0, 0, 0};
  std::vector<int> crossing_[3][2];  // per axis, the populations with c = -1 and c = +1
  mutable std::vector<unsigned char> send_[2], receive_[2];
  mutable double seconds_ = 0, copy_seconds_ = 0;
  // the axis posted and not yet completed (-1: none), its populations and receiving layers
  mutable int posted_axis_ = -1;
  mutable const std::vector<int>* posted_qs_[2] = {nullptr, nullptr};
  mutable Layer posted_layers_[2] = {Layer::ghost_low, Layer::ghost_low};
  mutable parallel::Comm::Pending pending_;
  mutable std::int64_t bytes_sent_ = 0;
};

}  // namespace cloglb::lbm
