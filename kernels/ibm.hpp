#pragma once
// Immersed-boundary transfer between Lagrangian markers and the lattice: regularised delta
// kernels, interpolation of a cell field to markers and spreading of marker forces to cells
// (Peskin 2002, Acta Numerica 11:479). Plain functions over plain arrays, lattice units: cell
// (i, j, k) of the padded grid has its centre at (i - 1/2, j - 1/2, k - 1/2) in interior
// coordinates measured from the lower domain face, i.e. interior cell 0 is centred at 0.5.
#include <cmath>
#include <cstdint>

namespace cloglb::kernels {

enum class DeltaKernel : int { roma3 = 3, peskin4 = 4 };

// 1-D kernel weight at distance r (in cells): Roma, Peskin & Berger (1999) 3-point, support
// |r| < 1.5; Peskin (2002) 4-point, support |r| < 2. Both sum to 1 and have zero first moment on
// the lattice for any offset.
double delta_weight(DeltaKernel k, double r);
inline int delta_support(DeltaKernel k) { return int(k); }
// The first cell (along one axis) of the stencil of a marker at x: the first whose centre c + 1/2
// lies within the support; the stencil has delta_support(k) cells from there.
inline int stencil_first(DeltaKernel k, double x) {
  return int(std::ceil(x - 0.5 - 0.5 * delta_support(k)));
}

struct MarkerGrid {
  std::int64_t ncell;    // padded cells (stride between components)
  std::int64_t sx, sxy;  // padded strides
  int n[3];              // interior cells
  bool periodic[3];      // wrap the kernel stencil across periodic faces
  // Optional cell flags [ncell], nonzero = not fluid. Weights of non-fluid cells, and of cells
  // beyond a non-periodic face, are dropped and the rest renormalised to sum to one, so a marker
  // near a wall neither spreads force into the solid nor loses any of it, and interpolation and
  // spreading stay adjoint. A marker whose whole stencil is solid gets no weight at all.
  const std::uint8_t* solid = nullptr;
  // The grid may hold only a box of the domain (a rank's block and the rim its markers reach):
  // n is then the domain's interior cells, which the faces and the periodic wrap refer to, and the
  // grid's interior cell 0 along axis a is the domain's cell origin[a] (along a periodic axis
  // modulo n[a]), with extent[a] cells (0: n[a], the whole domain). The caller keeps every
  // stencil inside the box; a cell beyond it would be dropped like one beyond a wall.
  int origin[3] = {0, 0, 0};
  int extent[3] = {0, 0, 0};
};

// Interpolation and spreading run over stencils computed once per set of marker positions (the
// multi-direct forcing interpolates and spreads several times per step at the same positions).
// Marker m's stencil occupies slots [m * stencil_size(k), (m + 1) * stencil_size(k)) of `cells`
// and `weights`, of which the first count[m] are used; the caller owns the arrays.
inline int stencil_size(DeltaKernel k) { return int(k) * int(k) * int(k); }
// Cells of the stencil of kernel k stretched to `width` cells per kernel unit (1 <= width <= 2).
int stencil_size(DeltaKernel k, double width);
struct Stencils {
  int size;             // stencil_size(k)
  int* count;           // [markers]
  std::int64_t* cells;  // [markers * size] padded cell indices
  double* weights;      // [markers * size] normalised weights
  // Optional: the 1-D weights of each marker, [markers * 3 * taps] (x taps, y taps, z taps), which
  // build_stencils writes when given, and the row form that find_rows derives from them.
  double* axis = nullptr;
  std::int32_t* rows = nullptr;  // [markers * taps^2]
  // Optional: [markers] 1 where the x taps cross a periodic face, written by build_stencils.
  // find_rows keeps those markers listed: on a grid of the whole domain their rows break at the
  // face, and a grid of a box across the face (a rank's, kernels::MarkerGrid::origin) must make
  // the same choice for the same sums.
  std::uint8_t* crosses_x_face = nullptr;
};
// `width` stretches the kernel to width cells per kernel unit (weights w(r / width) / width per
// axis, support width * delta_support(k)): 1 for the immersed boundary, 1-2 for the unresolved
// coupling's smoothing. Weights of cells beyond non-periodic faces and of solid cells are
// dropped and the rest renormalised.
void build_stencils(const MarkerGrid& g, DeltaKernel k, double width, const double* const x[3],
                    std::int64_t markers, const Stencils& out);
inline void build_stencils(const MarkerGrid& g, DeltaKernel k, const double* const x[3],
                           std::int64_t markers, const Stencils& out) {
  build_stencils(g, k, 1.0, x, markers, out);
}
// The row form, for stencils whose cells index a compact field: a marker whose whole taps^3 block
// was kept (every cell inside the domain, fluid and of nonzero weight, so its weights are the
// unnormalised products of its 1-D weights) and whose x-rows are runs of consecutive indices
// keeps the first index of each row, rows[m * taps^2 + b + taps c]; any other marker gets
// rows[m * taps^2] = -1 and stays listed. The row-form interpolation reads 9 indices and 9
// weights per marker instead of 27 of each.
int row_taps(const Stencils& s);
void find_rows(const Stencils& s, std::int64_t markers);

// u_marker[3][m] = sum over the stencil of w * u_cell[3][ncell].
void interpolate(const Stencils& s, std::int64_t ncell, const double* cell_field,
                 std::int64_t markers, double* const out[3]);
// cell_field[3][ncell] += sum over markers of w * F_marker * volume (force per marker volume ->
// density).
void spread(const Stencils& s, std::int64_t ncell, const double* const force[3],
            const double* volume, std::int64_t markers, double* cell_field);
// The same over a compact field of interleaved components, field[3 x + d], through the row form
// where a marker has it (find_rows) and the listed form otherwise. The row form contracts the
// taps axis by axis (x, then y, then z) on vectors of four values, a cell's three components and
// one unused: fewer operations and short dependency chains, and the same sums as the listed form
// to round-off (a different order, with fused multiply-adds). The field holds 3 cells + 1 values:
// the vector load of a row's last cell reads one value beyond it.
void interpolate_interleaved(const Stencils& s, const double* cell_field, std::int64_t markers,
                             double* const out[3]);

// The support: the cells any stencil reaches, in ascending order, found without sorting. First
// mark_stencil_cells sets mark[c] = 0 at every stencil cell (mark: [ncell], -1 elsewhere on
// entry; parallel by markers, equal stores). Then the grid is scanned in chunks of
// kSupportChunk cells: count_marked writes each chunk's marked cells to chunk_counts[chunk]
// ([support_chunks(ncell) + 1]) and returns their total n after turning the counts into each
// chunk's first position; list_marked writes the marked cells in order to support[0 .. n) and
// sets mark[support[k]] = k. The chunks, not the threads, fix the layout: the same result on any
// thread count.
inline constexpr std::int64_t kSupportChunk = 8192;
inline std::int64_t support_chunks(std::int64_t ncell) {
  return (ncell + kSupportChunk - 1) / kSupportChunk;
}
void mark_stencil_cells(const Stencils& s, std::int64_t markers, std::int32_t* mark);
std::int64_t count_marked(const std::int32_t* mark, std::int64_t ncell,
                          std::int64_t* chunk_counts);
void list_marked(std::int32_t* mark, std::int64_t ncell, const std::int64_t* chunk_counts,
                 std::int64_t* support);

// The stencils transposed for spreading over a compact field of `cells` support cells: for each
// cell, the markers whose stencil reaches it, in marker order, with their spreading weights w V
// (kernel weight times marker volume). Spreading then gathers per cell: each cell's sum has one
// writer and a fixed order, so it runs in parallel by cells, gives the same bits on any thread
// count, and no thread visits markers that do not reach its cells. (Listing the cells by their
// number of entries instead, so that consecutive cells loop equally often, made the spreading
// slower: its writes then scatter over the field.)
struct CellStencils {
  std::int64_t* first = nullptr;   // [cells + 1] cell k's entries are [first[k], first[k + 1])
  std::int32_t* marker = nullptr;  // [entries] marker indices (< 2^31)
  double* weight = nullptr;        // [entries] w V
};
// The entries the transposed stencils need: the markers' stencil cells, sum of count[m].
std::int64_t stencil_entries(const Stencils& s, std::int64_t markers);
// Fills `out` from stencils whose cells index the support 0 .. cells - 1, on up to `threads`
// threads (at most 1024), each counting and then filling the entries of its own range of markers
// (so each cell still lists its markers in order: the same result on any thread count). `counts`
// is scratch of threads x cells values.
void transpose_stencils(const Stencils& s, std::int64_t markers, const double* volume,
                        std::int64_t cells, int threads, std::int64_t* counts,
                        const CellStencils& out);
// The marker forces packed for spread_gathered: packed[4 m + d] = force[d][m], d < 3 (a marker's
// force is then one vector load; packed[4 m + 3] is unused).
void pack_markers(const double* const force[3], std::int64_t markers, double* packed);
// One marker's entry of it.
inline void pack_marker(const double* const force[3], std::int64_t m, double* packed) {
  for (int d = 0; d < 3; ++d) packed[4 * m + d] = force[d][m];
  packed[4 * m + 3] = 0.0;
}
// field[3 k + d] = scale[k] sum over k's entries of w V force_d of marker m (scale null: 1), from
// the packed forces; every cell of the field is written. The entries alternate between two sums,
// added at the end: half the chain of dependent additions, the same order on any thread count.
// The threads split the cells where their entries split evenly.
void spread_gathered(const CellStencils& t, std::int64_t cells, const double* packed,
                     const double* scale, double* field);

}  // namespace cloglb::kernels
