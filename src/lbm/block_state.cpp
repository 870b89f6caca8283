#include "lbm/block_state.hpp"

#include <cstring>
#include <stdexcept>

#include "kernels/d3q19.hpp"

namespace cloglb::lbm {

namespace {

template <class Real>
std::vector<Real> post_collision(const Fluid& f) {
  if constexpr (sizeof(Real) == 8)
    return f.post_collision_state64();
  else
    return f.post_collision_state32();
}

// Calls fn(local padded index, whole-grid padded index) over the block's interior cells.
template <class Fn>
void for_block_cells(const Fluid& f, Fn&& fn) {
  const PaddedGrid& g = f.grid();
  const PaddedGrid whole(f.config().cells);
  const auto& o = f.block().offset;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        fn(g.interior(i, j, k), whole.interior(i + o[0], j + o[1], k + o[2]));
}

}  // namespace

template <class Real>
std::vector<Real> gather_state(const Fluid& f) {
  constexpr int Q = d3q19::Q;
  std::vector<Real> mine = post_collision<Real>(f);
  const PaddedGrid& g = f.grid();
  if (f.comm().size() == 1) {  // the grid is this block: only the non-fluid slots to clear
    for (std::int64_t x = 0; x < g.ncell; ++x)
      if (f.cell_type(x) != CellType::fluid)
        for (int q = 0; q < Q; ++q) mine[q * g.ncell + x] = Real(0);
    return mine;
  }
  // a header with the block's place, then its interior cells' populations, q-major
  const parallel::Block& b = f.block();
  std::vector<std::byte> message(sizeof b + std::size_t(Q * g.interior_cells()) * sizeof(Real));
  std::memcpy(message.data(), &b, sizeof b);
  Real* packed = reinterpret_cast<Real*>(message.data() + sizeof b);
  for (int q = 0; q < Q; ++q)
    for_block_cells(f, [&](std::int64_t x, std::int64_t) {
      *packed++ = f.cell_type(x) == CellType::fluid ? mine[q * g.ncell + x] : Real(0);
    });
  mine = {};
  const parallel::Comm::Gathered parts = f.comm().gather(message.data(), message.size());
  message = {};
  if (!f.comm().is_root()) return {};
  const PaddedGrid whole(f.config().cells);
  std::vector<Real> out(std::size_t(Q * whole.ncell), Real(0));
  for (int r = 0; r < f.comm().size(); ++r) {
    parallel::Block pb;
    std::memcpy(&pb, parts.at(r), sizeof pb);
    const std::int64_t cells = std::int64_t(pb.cells[0]) * pb.cells[1] * pb.cells[2];
    if (parts.size(r) != sizeof pb + std::size_t(Q * cells) * sizeof(Real))
      throw std::logic_error("a block's populations do not match its size");
    // row by row: a block's x-rows are runs of the whole grid's
    const std::byte* v = parts.at(r) + sizeof pb;
    const std::size_t row = std::size_t(pb.cells[0]) * sizeof(Real);
    for (int q = 0; q < Q; ++q)
      for (int k = 0; k < pb.cells[2]; ++k)
        for (int j = 0; j < pb.cells[1]; ++j, v += row)
          std::memcpy(&out[q * whole.ncell +
                           whole.interior(pb.offset[0], j + pb.offset[1], k + pb.offset[2])],
                      v, row);
  }
  return out;
}

template <class Real>
std::vector<Real> block_part(const Fluid& f, const std::vector<Real>& whole_state) {
  constexpr int Q = d3q19::Q;
  const PaddedGrid& g = f.grid();
  const PaddedGrid whole(f.config().cells);
  if (whole_state.size() != std::size_t(Q * whole.ncell))
    throw std::invalid_argument("checkpoint populations do not match this grid");
  std::vector<Real> out(std::size_t(Q * g.ncell), Real(0));
  for (int q = 0; q < Q; ++q)
    for_block_cells(f, [&](std::int64_t x, std::int64_t y) {
      out[q * g.ncell + x] = whole_state[q * whole.ncell + y];
    });
  return out;
}

template std::vector<double> gather_state<double>(const Fluid&);
template std::vector<float> gather_state<float>(const Fluid&);
template std::vector<double> block_part<double>(const Fluid&, const std::vector<double>&);
template std::vector<float> block_part<float>(const Fluid&, const std::vector<float>&);

std::vector<std::vector<std::uint8_t>> gather_interior_flags(const Fluid& fluid) {
  const auto& g = fluid.grid();
  std::vector<std::uint8_t> interior;
  interior.reserve(std::size_t(g.interior_cells()));
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) interior.push_back(fluid.flags()[g.interior(i, j, k)]);
  return fluid.comm().all_gather(interior);
}

}  // namespace cloglb::lbm
