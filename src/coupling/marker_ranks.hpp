#pragma once
// The immersed boundary's markers over the ranks of a distributed fluid. The particles (and so
// all markers' positions) are on every rank; a marker is owned by the rank whose block holds its
// cell. Each rank works on a box of the domain: its block, the rim of two cells that its owned
// markers' stencils reach (the valid region), and the rim beyond that the stencils of the ghost
// markers reach (every marker of another rank whose stencil touches the valid region). Spreading
// every local marker into the box in marker order then gives each cell of the valid region the
// bits of a single rank, and interpolation at the owned markers reads only those cells. Per
// forcing iteration the ghosts' values come from their owners (share); once per step the streamed
// moments of the box's cells beyond the block come from the ranks that hold them. On one rank the
// box is the fluid's grid itself and nothing is copied.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "kernels/ibm.hpp"
#include "lbm/fluid.hpp"
#include "parallel/block_map.hpp"

namespace cloglb::coupling {

class MarkerRanks {
 public:
  MarkerRanks(const lbm::Fluid& fluid, kernels::DeltaKernel kernel);

  bool distributed() const { return fluid_.comm().size() > 1; }
  // The box as a marker grid (its cell flags gathered from the ranks at the first call: the
  // geometry is complete by then).
  kernels::MarkerGrid grid();
  // Sorts all markers (positions in interior coordinates, spheres' markers consecutive) into
  // this rank's owned and ghost markers, and the lists the ranks exchange. reach[s]: the largest
  // distance of sphere s's markers from its centre (cells), to skip the spheres far from the box.
  void assign(const double* const position[3], const std::vector<std::size_t>& first,
              const std::vector<Eigen::Vector3d>& centre, const std::vector<double>& reach);
  // The rank whose block holds the cell of point x (interior coordinates): a sphere's owner, which
  // adds up the sums over its markers and cells.
  int owner_of(const Eigen::Vector3d& x) const;
  // This rank's markers, owned and ghost, in marker order (their global indices).
  const std::vector<std::int64_t>& local() const { return local_; }
  const std::vector<std::uint8_t>& owned() const { return owned_; }
  // Sets the ghost markers' x[3] (local arrays) to their owners' values.
  void share(double* const x[3]);

  // The box cells (padded indices of grid()) whose moments the forcing needs, sorted; the
  // ranks agree on which of them each sends.
  void set_support(const std::int64_t* cells, std::int64_t n);
  // The streamed moments at the support (Fluid::streamed_moments), from this block and the others.
  void streamed_moments(double* rho, double* const j[3]);
  // The fluid's padded index of box cell k of the support, -1 where another block holds it.
  const std::vector<std::int64_t>& support_in_block() const { return in_block_; }

  // The box's padded cells (its per-cell arrays' length).
  std::int64_t cells() const { return box_.ncell; }
  // Bytes sent so far (shares and moments), and the bytes its arrays hold.
  std::int64_t bytes_sent() const { return bytes_sent_; }
  double held_bytes() const;

 private:
  int owner_of_cell(const std::array<int, 3>& cell) const;  // of a global interior cell
  std::array<int, 3> global_cell(std::int64_t box_index) const;
  // Sends send_buffer_[i] to partner i and receives receive_buffer_[i] (sized by the caller).
  void exchange_buffers(int tag);
  bool stencil_touches(const double x[3], const std::array<int, 3>& lo,
                       const std::array<int, 3>& hi) const;

  const lbm::Fluid& fluid_;
  kernels::DeltaKernel kernel_;
  bool identity_;                      // the box is the fluid's grid (one block on every axis)
  std::array<int, 3> n_{};             // the domain's cells
  std::array<bool, 3> periodic_{};
  std::array<int, 3> origin_{}, extent_{};  // the box (global cell of its interior cell 0)
  lbm::PaddedGrid box_;
  std::vector<std::uint8_t> flags_;    // the box's cell flags (unless identity_)
  parallel::BlockMap blocks_;          // every rank's block
  // The valid region of each rank (its block widened by the owned stencils' reach, clipped to
  // non-periodic faces), and the ranks this one exchanges with.
  std::vector<std::array<int, 3>> valid_lo_, valid_length_;
  std::vector<int> partners_;
  std::vector<int> partner_of_;  // [rank] its index in partners_, -1 if it is none
  std::vector<std::int64_t> local_;
  std::vector<std::uint8_t> owned_;
  std::vector<std::vector<std::int32_t>> send_markers_, receive_markers_;  // [partner] local ids
  std::vector<std::int64_t> in_block_;                        // [support] fluid index or -1
  std::vector<std::vector<std::int64_t>> wanted_, requested_;  // [partner] support ids; fluid ids
  std::vector<std::vector<double>> send_buffer_, receive_buffer_;
  std::vector<std::int64_t> scratch_cells_;
  std::vector<double> scratch_rho_, scratch_j_[3];
  std::int64_t bytes_sent_ = 0;
};

}  // namespace cloglb::coupling
