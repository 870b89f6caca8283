#include "coupling/marker_ranks.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/memory.hpp"
#include "lbm/block_state.hpp"

namespace cloglb::coupling {

namespace {

// The cells an owned marker's stencil reaches beyond its block, on either side (the 3- and
// 4-point kernels: first = ceil(x - 2) or ceil(x - 2.5) >= offset - 2, and at most 2 beyond the
// block's last cell).
constexpr int kValidRim = 2;

int wrap(int c, int n) {
  c %= n;
  return c < 0 ? c + n : c;
}

// An interval of cells [lo, lo + length) along an axis; along a periodic axis it may start below
// zero and wraps; length >= the axis' cells: all of it.
struct Span {
  int lo, length;
};

bool contains(const Span& s, int c, int n, bool periodic) {
  if (s.length >= n) return !periodic ? (c >= 0 && c < n) : true;
  if (periodic) return wrap(c - s.lo, n) < s.length;
  return c >= s.lo && c < s.lo + s.length;
}

bool overlaps(const Span& a, const Span& b, int n, bool periodic) {
  if (a.length >= n || b.length >= n) return true;
  if (periodic) return wrap(b.lo - a.lo, n) < a.length || wrap(a.lo - b.lo, n) < b.length;
  return a.lo < b.lo + b.length && b.lo < a.lo + a.length;
}

// A block widened by `rim` cells on each side, clipped to the faces of a non-periodic axis; an
// axis the block spans whole stays whole.
Span widened(int offset, int cells, int rim, int n, bool periodic) {
  if (cells >= n || (periodic && cells + 2 * rim >= n)) return {0, n};
  if (periodic) return {offset - rim, cells + 2 * rim};
  const int lo = std::max(0, offset - rim), hi = std::min(n, offset + cells + rim);
  return {lo, hi - lo};
}

}  // namespace

MarkerRanks::MarkerRanks(const lbm::Fluid& fluid, kernels::DeltaKernel kernel)
    : fluid_(fluid), kernel_(kernel), blocks_(fluid.comm(), fluid.block().offset, fluid.grid().n) {
  const auto& config = fluid.config();
  const parallel::Comm& comm = fluid.comm();
  n_ = config.cells;
  periodic_ = lbm::periodic_axes(config.faces);
  const int taps = kernels::delta_support(kernel);
  // the ghosts' stencils touch the valid region and reach taps - 1 cells beyond it
  const int box_rim = kValidRim + taps - 1;
  const int ranks = comm.size();
  auto box_of = [&](int q, int rim) {
    std::array<Span, 3> s;
    for (int a = 0; a < 3; ++a)
      s[a] = widened(blocks_.offset(q)[a], blocks_.cells(q)[a], rim, n_[a], periodic_[a]);
    return s;
  };
  std::vector<std::array<Span, 3>> boxes, blocks;
  for (int q = 0; q < ranks; ++q) {
    const auto valid = box_of(q, kValidRim);
    std::array<int, 3> lo, hi;
    for (int a = 0; a < 3; ++a) lo[a] = valid[a].lo, hi[a] = valid[a].length;
    valid_lo_.push_back(lo);
    valid_length_.push_back(hi);
    boxes.push_back(box_of(q, box_rim));
    blocks.push_back(box_of(q, 0));
  }
  const int me = comm.rank();
  for (int a = 0; a < 3; ++a) origin_[a] = boxes[me][a].lo, extent_[a] = boxes[me][a].length;
  identity_ = ranks == 1;
  box_ = identity_ ? fluid.grid() : lbm::PaddedGrid(extent_);
  auto meet = [&](const std::array<Span, 3>& x, const std::array<Span, 3>& y) {
    for (int a = 0; a < 3; ++a)
      if (!overlaps(x[a], y[a], n_[a], periodic_[a])) return false;
    return true;
  };
  for (int q = 0; q < ranks; ++q)
    if (q != me && (meet(boxes[me], blocks[q]) || meet(boxes[q], blocks[me])))
      partners_.push_back(q);
  partner_of_.assign(std::size_t(ranks), -1);
  for (std::size_t i = 0; i < partners_.size(); ++i) partner_of_[partners_[i]] = int(i);
  send_markers_.resize(partners_.size());
  receive_markers_.resize(partners_.size());
  wanted_.resize(partners_.size());
  requested_.resize(partners_.size());
  send_buffer_.resize(partners_.size());
  receive_buffer_.resize(partners_.size());
}

int MarkerRanks::owner_of_cell(const std::array<int, 3>& c) const { return blocks_.owner(c); }

int MarkerRanks::owner_of(const Eigen::Vector3d& x) const {
  std::array<int, 3> cell;
  for (int a = 0; a < 3; ++a) {
    const int c = int(std::floor(x[a]));
    cell[a] = periodic_[a] ? wrap(c, n_[a]) : std::clamp(c, 0, n_[a] - 1);
  }
  return owner_of_cell(cell);
}

std::array<int, 3> MarkerRanks::global_cell(std::int64_t box_index) const {
  const auto p = box_.coords(box_index);
  std::array<int, 3> c;
  for (int a = 0; a < 3; ++a) {
    c[a] = origin_[a] + p[a] - 1;
    if (periodic_[a]) c[a] = wrap(c[a], n_[a]);
  }
  return c;
}

kernels::MarkerGrid MarkerRanks::grid() {
  const auto& g = fluid_.grid();
  if (identity_)
    return {g.ncell,
            g.sx,
            g.sxy,
            {n_[0], n_[1], n_[2]},
            {periodic_[0], periodic_[1], periodic_[2]},
            fluid_.flags()};
  if (flags_.empty()) {
    // every block's interior flags, once: the box takes its cells' from their blocks
    const auto all = lbm::gather_interior_flags(fluid_);
    flags_.assign(std::size_t(box_.ncell), 1);  // the box's own padding: never in a stencil
    for (int k = 0; k < extent_[2]; ++k)
      for (int j = 0; j < extent_[1]; ++j)
        for (int i = 0; i < extent_[0]; ++i) {
          const std::int64_t idx = box_.interior(i, j, k);
          const std::array<int, 3> c = global_cell(idx);
          bool beyond = false;
          for (int a = 0; a < 3; ++a) beyond |= c[a] < 0 || c[a] >= n_[a];
          if (beyond) continue;
          const int q = owner_of_cell(c);
          const auto& o = blocks_.offset(q);
          const auto& b = blocks_.cells(q);
          flags_[std::size_t(idx)] =
              all[q][std::size_t(c[0] - o[0]) +
                     std::size_t(b[0]) *
                         (std::size_t(c[1] - o[1]) + std::size_t(b[1]) * (c[2] - o[2]))];
        }
  }
  kernels::MarkerGrid mg{box_.ncell,
                         box_.sx,
                         box_.sxy,
                         {n_[0], n_[1], n_[2]},
                         {periodic_[0], periodic_[1], periodic_[2]},
                         flags_.data()};
  for (int a = 0; a < 3; ++a) mg.origin[a] = origin_[a], mg.extent[a] = extent_[a];
  return mg;
}

bool MarkerRanks::stencil_touches(const double x[3], const std::array<int, 3>& lo,
                                  const std::array<int, 3>& length) const {
  const int taps = kernels::delta_support(kernel_);
  for (int a = 0; a < 3; ++a) {
    const int first = kernels::stencil_first(kernel_, x[a]);
    bool touches = false;
    for (int t = 0; t < taps && !touches; ++t)
      touches = contains({lo[a], length[a]}, first + t, n_[a], periodic_[a]);
    if (!touches) return false;
  }
  return true;
}

void MarkerRanks::assign(const double* const position[3], const std::vector<std::size_t>& first,
                         const std::vector<Eigen::Vector3d>& centre,
                         const std::vector<double>& reach) {
  local_.clear();
  owned_.clear();
  for (auto& l : send_markers_) l.clear();
  for (auto& l : receive_markers_) l.clear();
  const int me = fluid_.comm().rank();
  const double margin = kernels::delta_support(kernel_) + 1.0;
  for (std::size_t s = 0; s + 1 < first.size(); ++s) {
    // a sphere whose markers' stencils cannot reach the box has no marker here
    bool near = true;
    for (int a = 0; a < 3 && near; ++a) {
      const int lo = int(std::floor(centre[s][a] - reach[s] - margin));
      const int hi = int(std::ceil(centre[s][a] + reach[s] + margin));
      near = overlaps({lo, hi - lo + 1}, {origin_[a], extent_[a]}, n_[a], periodic_[a]);
    }
    if (!near) continue;
    for (std::size_t m = first[s]; m < first[s + 1]; ++m) {
      const double x[3] = {position[0][m], position[1][m], position[2][m]};
      const int owner = owner_of(Eigen::Vector3d(x[0], x[1], x[2]));
      if (owner == me) {
        const auto id = std::int32_t(local_.size());
        local_.push_back(std::int64_t(m));
        owned_.push_back(1);
        for (std::size_t i = 0; i < partners_.size(); ++i)
          if (stencil_touches(x, valid_lo_[partners_[i]], valid_length_[partners_[i]]))
            send_markers_[i].push_back(id);
      } else if (stencil_touches(x, valid_lo_[me], valid_length_[me])) {
        if (partner_of_[owner] < 0)
          throw std::logic_error("immersed boundary: marker " + std::to_string(m) +
                                 " is owned by rank " + std::to_string(owner) +
                                 ", which does not exchange with rank " + std::to_string(me));
        receive_markers_[partner_of_[owner]].push_back(std::int32_t(local_.size()));
        local_.push_back(std::int64_t(m));
        owned_.push_back(0);
      }
    }
  }
}

void MarkerRanks::exchange_buffers(int tag) {
  std::vector<parallel::Comm::Send> sends;
  std::vector<parallel::Comm::Receive> receives;
  for (std::size_t i = 0; i < partners_.size(); ++i) {
    sends.push_back(
        {partners_[i], tag, send_buffer_[i].data(), send_buffer_[i].size() * sizeof(double)});
    receives.push_back(
        {partners_[i], tag, receive_buffer_[i].data(), receive_buffer_[i].size() * sizeof(double)});
    bytes_sent_ += std::int64_t(send_buffer_[i].size() * sizeof(double));
  }
  fluid_.comm().exchange(sends, receives);
}

void MarkerRanks::share(double* const x[3]) {
  if (partners_.empty()) return;
  for (std::size_t i = 0; i < partners_.size(); ++i) {
    auto& out = send_buffer_[i];
    out.resize(3 * send_markers_[i].size());
    for (std::size_t k = 0; k < send_markers_[i].size(); ++k)
      for (int d = 0; d < 3; ++d) out[3 * k + d] = x[d][send_markers_[i][k]];
    receive_buffer_[i].resize(3 * receive_markers_[i].size());
  }
  exchange_buffers(71);
  for (std::size_t i = 0; i < partners_.size(); ++i)
    for (std::size_t k = 0; k < receive_markers_[i].size(); ++k)
      for (int d = 0; d < 3; ++d) x[d][receive_markers_[i][k]] = receive_buffer_[i][3 * k + d];
}

void MarkerRanks::set_support(const std::int64_t* cells, std::int64_t n) {
  in_block_.assign(cells, cells + n);
  if (identity_) return;
  const auto& g = fluid_.grid();
  const auto& o = fluid_.block().offset;
  for (auto& w : wanted_) w.clear();
  std::vector<std::vector<std::int64_t>> ask(partners_.size());
  for (std::int64_t k = 0; k < n; ++k) {
    const std::array<int, 3> c = global_cell(cells[k]);
    const int owner = owner_of_cell(c);
    if (owner == fluid_.comm().rank()) {
      in_block_[k] = g.interior(c[0] - o[0], c[1] - o[1], c[2] - o[2]);
      continue;
    }
    in_block_[k] = -1;
    const int p = partner_of_[owner];
    if (p < 0)
      throw std::logic_error("immersed boundary: a support cell of rank " +
                             std::to_string(fluid_.comm().rank()) + " lies in rank " +
                             std::to_string(owner) + "'s block, beyond its partners");
    wanted_[p].push_back(k);
    ask[p].push_back(c[0] + std::int64_t(n_[0]) * (c[1] + std::int64_t(n_[1]) * c[2]));
  }
  // how many each asks of the other, then which cells
  std::vector<std::int64_t> counts(partners_.size());
  std::vector<parallel::Comm::Send> sends;
  std::vector<parallel::Comm::Receive> receives;
  constexpr int kCountTag = 72, kCellTag = 73;
  std::vector<std::int64_t> mine(partners_.size());
  for (std::size_t i = 0; i < partners_.size(); ++i) {
    mine[i] = std::int64_t(ask[i].size());
    sends.push_back({partners_[i], kCountTag, &mine[i], sizeof(std::int64_t)});
    receives.push_back({partners_[i], kCountTag, &counts[i], sizeof(std::int64_t)});
  }
  fluid_.comm().exchange(sends, receives);
  sends.clear();
  receives.clear();
  for (std::size_t i = 0; i < partners_.size(); ++i) {
    requested_[i].resize(std::size_t(counts[i]));
    sends.push_back({partners_[i], kCellTag, ask[i].data(), ask[i].size() * sizeof(std::int64_t)});
    receives.push_back({partners_[i], kCellTag, requested_[i].data(),
                        requested_[i].size() * sizeof(std::int64_t)});
  }
  fluid_.comm().exchange(sends, receives);
  for (auto& r : requested_)
    for (auto& cell : r) {
      const int i = int(cell % n_[0]), j = int((cell / n_[0]) % n_[1]),
                kz = int(cell / (std::int64_t(n_[0]) * n_[1]));
      cell = g.interior(i - o[0], j - o[1], kz - o[2]);
    }
}

void MarkerRanks::streamed_moments(double* rho, double* const j[3]) {
  const std::int64_t n = std::int64_t(in_block_.size());
  if (identity_) {
    fluid_.streamed_moments(in_block_.data(), n, rho, j);
    return;
  }
  // this block's support cells and the cells the partners asked for, in one pass
  scratch_cells_.clear();
  for (std::int64_t k = 0; k < n; ++k)
    if (in_block_[k] >= 0) scratch_cells_.push_back(in_block_[k]);
  const std::size_t own = scratch_cells_.size();
  for (const auto& r : requested_) scratch_cells_.insert(scratch_cells_.end(), r.begin(), r.end());
  const std::size_t total = scratch_cells_.size();
  scratch_rho_.resize(total);
  for (auto& v : scratch_j_) v.resize(total);
  double* sj[3] = {scratch_j_[0].data(), scratch_j_[1].data(), scratch_j_[2].data()};
  fluid_.streamed_moments(scratch_cells_.data(), std::int64_t(total), scratch_rho_.data(), sj);
  std::size_t at = 0;
  for (std::int64_t k = 0; k < n; ++k)
    if (in_block_[k] >= 0) {
      rho[k] = scratch_rho_[at];
      for (int d = 0; d < 3; ++d) j[d][k] = sj[d][at];
      ++at;
    }
  at = own;
  for (std::size_t i = 0; i < partners_.size(); ++i) {
    auto& out = send_buffer_[i];
    out.resize(4 * requested_[i].size());
    for (std::size_t k = 0; k < requested_[i].size(); ++k, ++at) {
      out[4 * k] = scratch_rho_[at];
      for (int d = 0; d < 3; ++d) out[4 * k + 1 + d] = sj[d][at];
    }
    receive_buffer_[i].resize(4 * wanted_[i].size());
  }
  exchange_buffers(74);
  for (std::size_t i = 0; i < partners_.size(); ++i)
    for (std::size_t k = 0; k < wanted_[i].size(); ++k) {
      const std::int64_t s = wanted_[i][k];
      rho[s] = receive_buffer_[i][4 * k];
      for (int d = 0; d < 3; ++d) j[d][s] = receive_buffer_[i][4 * k + 1 + d];
    }
}

double MarkerRanks::held_bytes() const {
  double b = bytes_held(flags_) + bytes_held(local_) + bytes_held(owned_) + bytes_held(in_block_) +
             bytes_held(scratch_cells_) + bytes_held(scratch_rho_);
  for (const auto& v : scratch_j_) b += bytes_held(v);
  for (const auto* lists : {&send_markers_, &receive_markers_})
    for (const auto& l : *lists) b += bytes_held(l);
  for (const auto* lists : {&wanted_, &requested_})
    for (const auto& l : *lists) b += bytes_held(l);
  for (const auto* lists : {&send_buffer_, &receive_buffer_})
    for (const auto& l : *lists) b += bytes_held(l);
  return b;
}

}  // namespace cloglb::coupling
