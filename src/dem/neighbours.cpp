#include "dem/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cloglb::dem {

namespace {

// At most this many cells along an axis, so that a cell's key (x + nx (y + ny z)) fits 64 bits;
// a box wider than that gets cells larger than the reach, which only adds candidates.
constexpr std::int64_t kMaxCellsPerAxis = std::int64_t(1) << 20;

// The own cell and the 13 neighbours ahead of it (z, then y, then x first nonzero positive).
constexpr int kHalfStencil[14][3] = {{0, 0, 0},   {1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0},
                                     {-1, -1, 1}, {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1},
                                     {1, 0, 1},   {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};

}  // namespace

std::vector<std::pair<int, int>> NeighbourList::pairs_within(const Particles& p, const Box& box,
                                                             double gap_cutoff) {
  std::vector<std::pair<int, int>> out;
  const int n = int(p.size());
  if (n < 2) return out;
  const double r_max = *std::max_element(p.radius.begin(), p.radius.end());
  const double reach = 2 * r_max + gap_cutoff;  // largest centre distance of a pair
  std::array<std::int64_t, 3> cells{};
  std::array<double, 3> size{};
  for (int a = 0; a < 3; ++a) {
    const double L = box.hi[a] - box.lo[a];
    cells[a] = std::int64_t(std::clamp(std::floor(L / reach), 1.0, double(kMaxCellsPerAxis)));
    // with fewer than 3 cells a periodic axis would visit the same cell twice
    if (box.periodic[a] && cells[a] < 3) cells[a] = 1;
    size[a] = L / double(cells[a]);
  }
  auto cell_of = [&](int i, int a) {
    const double c = std::floor((p.position[a][i] - box.lo[a]) / size[a]);
    // particles just outside a wall stay in the edge cell; a non-finite position (a run going
    // unstable, which the health check reports at the next output) in the first, never past
    // the grid
    if (!std::isfinite(c)) return std::int64_t(0);
    return std::int64_t(std::clamp(c, 0.0, double(cells[a] - 1)));
  };
  auto key = [&](const std::int64_t c[3]) { return c[0] + cells[0] * (c[1] + cells[1] * c[2]); };
  // Buckets of particles: one per cell of the grid while it has at most a few cells per particle
  // (the fast path, with neighbouring cells adjacent in memory); beyond that a hash table of the
  // occupied cells only (spatial hashing, Teschner et al. 2003), so that memory grows with the
  // particles, not with the box's volume. Cells that share a bucket are told apart by each
  // particle's own key.
  const double grid_cells = double(cells[0]) * double(cells[1]) * double(cells[2]);
  const bool hashed = grid_cells > 4.0 * n + 4096;
  std::size_t buckets = 1;
  if (hashed)
    while (buckets < 2 * std::size_t(n)) buckets *= 2;
  else
    buckets = std::size_t(grid_cells);
  auto bucket_of = [&](std::int64_t k) {
    // a 64-bit multiplicative hash (Knuth), the high bits picked by the mask's width
    return hashed ? std::size_t((std::uint64_t(k) * 0x9E3779B97F4A7C15ull) >> 32) & (buckets - 1)
                  : std::size_t(k);
  };
  // The particles sorted by bucket (a counting sort, ascending index within a bucket), with
  // their positions in that order: each neighbouring cell's candidates are one contiguous range.
  std::vector<std::int64_t> cell_key(n), cell_at[3];
  for (auto& c : cell_at) c.resize(n);
  std::vector<std::int32_t> start(buckets + 1, 0), order(n);
  for (int i = 0; i < n; ++i) {
    const std::int64_t c[3] = {cell_of(i, 0), cell_of(i, 1), cell_of(i, 2)};
    for (int a = 0; a < 3; ++a) cell_at[a][i] = c[a];
    cell_key[i] = key(c);
    ++start[bucket_of(cell_key[i]) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  {
    std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) order[fill[bucket_of(cell_key[i])]++] = i;
  }
  std::vector<double> sorted[3];
  for (int a = 0; a < 3; ++a) {
    sorted[a].resize(n);
    for (int m = 0; m < n; ++m) sorted[a][m] = p.position[a][order[m]];
  }
  // each thread collects its own pairs; the merged list is sorted, so it does not depend on the
  // thread count
#pragma omp parallel if (n > 4096)
  {
    std::vector<std::pair<int, int>> mine;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      const std::int64_t ci[3] = {cell_at[0][i], cell_at[1][i], cell_at[2][i]};
      const Eigen::Vector3d xi = p.x(i);
      // Half the stencil: the particle's own cell (partners of higher index) and the 13 cells
      // ahead of it; a pair in two different cells is found from the cell that has the other
      // ahead, once (cells ahead by +1 and -1 differ: a periodic axis has 1 or at least 3 cells).
      for (const auto& d : kHalfStencil) {
        std::int64_t c[3] = {ci[0] + d[0], ci[1] + d[1], ci[2] + d[2]};
        bool skip = false;
        for (int a = 0; a < 3; ++a) {
          if (cells[a] == 1 && d[a] != 0) skip = true;  // one cell spans the axis: visit it once
          if (c[a] < 0 || c[a] >= cells[a]) {
            if (box.periodic[a])
              c[a] = (c[a] + cells[a]) % cells[a];
            else
              skip = true;
          }
        }
        if (skip) continue;
        const bool own = d[0] == 0 && d[1] == 0 && d[2] == 0;
        const std::int64_t k = key(c);
        const std::size_t b = bucket_of(k);
        for (std::int32_t m = start[b]; m < start[b + 1]; ++m) {
          const int j = order[m];
          if ((own && j <= i) || (hashed && cell_key[j] != k)) continue;
          // squared distances, no root: a pair within rounding of the list's cutoff is beyond
          // every interaction's range (the skin lies between), so its side makes no difference
          const double d2 =
              box.separation(xi, {sorted[0][m], sorted[1][m], sorted[2][m]}).squaredNorm();
          const double reach_ij = p.radius[i] + p.radius[j] + gap_cutoff;
          if (d2 < reach_ij * reach_ij) mine.emplace_back(std::min(i, j), std::max(i, j));
        }
      }
    }
#pragma omp critical
    out.insert(out.end(), mine.begin(), mine.end());
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool NeighbourList::update(const Particles& p, const Box& box) {
  bool rebuild = builds_ == 0 || reference_[0].size() != p.size();
  if (!rebuild) {
    const double limit = 0.25 * skin_ * skin_;
    const long n = long(p.size());
    int moved_far = 0;
#pragma omp parallel for schedule(static) reduction(| : moved_far) if (n > 4096)
    for (long i = 0; i < n; ++i) {
      const Eigen::Vector3d moved =
          box.separation({reference_[0][i], reference_[1][i], reference_[2][i]}, p.x(i));
      moved_far |= moved.squaredNorm() > limit;
    }
    rebuild = moved_far != 0;
  }
  if (!rebuild) return false;
  previous_ = std::move(pairs_);
  pairs_ = pairs_within(p, box, range_ + skin_);
  for (int a = 0; a < 3; ++a) reference_[a] = p.position[a];
  ++builds_;
  return true;
}

std::vector<std::size_t> NeighbourList::remap(const std::vector<int>& map) {
  std::vector<std::size_t> kept;
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const int i = map[pairs_[k].first], j = map[pairs_[k].second];
    if (i < 0 || j < 0) continue;
    pairs.emplace_back(i, j);  // the order is kept, so the list stays sorted
    kept.push_back(k);
  }
  pairs_ = std::move(pairs);
  previous_.clear();
  for (auto& r : reference_) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < map.size(); ++i)
      if (map[i] >= 0) r[map[i]] = r[i], ++n;
    r.resize(n);
  }
  return kept;
}

}  // namespace cloglb::dem
