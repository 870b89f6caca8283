#pragma once
// Memory a part of a run holds, by what it scales with, so that a run can print bytes per cell
// and per particle for the terms that are on (and `cloglb check` can estimate them). The parts
// count their own arrays (by capacity, what is really held) or, for particles not created yet,
// the element sizes of the arrays they will fill; tests compare the two.
#include <string>
#include <vector>

namespace cloglb {

struct MemoryUse {
  std::string part;         // e.g. "fluid", "immersed boundary", "DEM"
  double per_cell = 0;      // bytes per padded lattice cell
  double per_particle = 0;  // bytes per particle (at the case's particle size)
  double per_pair = 0;      // bytes per neighbour pair (contact histories)
  std::string detail;       // what the bytes are, for the printed table
};

template <class T>
double bytes_held(const std::vector<T>& v) {
  return double(v.capacity()) * double(sizeof(T));
}

}  // namespace cloglb
