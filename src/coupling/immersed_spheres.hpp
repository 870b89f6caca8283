#pragma once
// Immersed-boundary coupling of spheres to the lattice fluid: direct forcing (Uhlmann 2005;
// Breugem 2012, J. Comput. Phys. 231:4469) with the Guo-forcing relation u = u* + F/(2 rho), the
// marker forces solved so that the velocity the collision sees at the markers is the rigid-body
// velocity (to a slip tolerance; kernels/marker_forcing.hpp). The
// streamed moments are gathered at the kernel-support cells before the fused sweep (Fluid::step's
// hook), so the forcing acts in the same step and is not lagged. The spheres' motion is set from
// outside (prescribed, or by the DEM in ResolvedCoupling). Lattice units throughout.
#include <Eigen/Core>
#include <vector>

#include "core/names.hpp"
#include "coupling/lubrication.hpp"
#include "coupling/marker_ranks.hpp"
#include "coupling/markers.hpp"
#include "kernels/ibm.hpp"
#include "kernels/marker_forcing.hpp"
#include "lbm/fluid.hpp"

namespace cloglb::coupling {

// Marker retraction (cells) that gives a sphere of this many cells per diameter its nominal
// hydrodynamic radius with Roma's kernel, for the forcing scheme (solved, or the default 3
// multi-direct sweeps). The retraction sets the hydrodynamic radius (Breugem 2012 proposes 0.3
// for his scheme); a fixed one leaves the coarse spheres too large. Both tables come from the
// drag of simple cubic arrays at c = 0.064 and 0.216 against Zick & Homsy at 6, 8, 12 and 16
// cells per diameter, interpolated linearly in 1/D^2 between them (extrapolated beyond), averaged
// over sub-cell positions at tau = 1: validation/ibm_drag/calibrate_retraction recomputes both
// (calibrated_retraction_table.hpp, and with --sweeps 3 calibrated_sweep_retraction_table.hpp).
// Other fractions, the rotating sphere, the lubricated approaches and
// the settling sphere are the independent checks.
double calibrated_retraction(double diameter_cells, bool solved_forcing);

inline constexpr Named<kernels::DeltaKernel> kDeltaKernelNames[] = {
    {kernels::DeltaKernel::roma3, "roma3"}, {kernels::DeltaKernel::peskin4, "peskin4"}};

// The Navier slip length (cells) the solved forcing allows at its markers, on the tangential
// force only (kernels/marker_forcing.hpp: the compliance c = b / (rho nu), so the steady state does
// not depend on tau). Without it the exact no-slip solution over-resolves a gap between two
// spheres narrower than about a cell, by an amount that depends on where the gap falls on the
// grid, and matches Brenner at a wall by accident of the same ill-conditioning
// (validation/lubrication/slip_length.md). 0.035 cells is the smallest tangential slip of that
// scan whose resolved resistance stays below the law at every gap (so the lubrication correction
// only adds) and depends on the alignment by less than 2% of the law. On every force component
// (the form before) the compliance also let fluid through the surface in proportion to the
// pressure: dense arrays, whose drag is carried by pressure, lost up to twice as much drag. The
// far-field effect, a hydrodynamic radius shorter by a few b, is in the retraction's calibration.
inline constexpr double kMarkerSlipLengthCells = 0.035;

// Defaults: Roma's 3-point kernel, the forcing solved to a slip tolerance with the markers' slip
// length (kernels/marker_forcing.hpp), the calibrated retraction. The solved forcing does not
// depend on tau; with its lubrication switches (coupling/lubrication.hpp) it passes the driven
// approaches at the fouling cases' tau = 2. Fixed multi-direct sweeps (iterations > 0, the former
// default) leave a slip that grows with tau (docs/coupling-notes.md): their retraction and sharp
// lubrication cutoff hold at tau = 1. Peskin's 4-point kernel would need its own calibration.
struct IbmParams {
  kernels::DeltaKernel kernel = kernels::DeltaKernel::roma3;
  int iterations = 0;  // 0: solved to the slip tolerance; > 0: that many multi-direct sweeps
  double slip_tolerance = 1e-3;  // rms marker slip left, over the one without forcing
  int max_iterations = 200;      // of the conjugate-gradient forcing solve
  double retraction = -1.0;  // cells inside the surface; negative: calibrated_retraction(D, ...)
  double slip_length = kMarkerSlipLengthCells;  // of the solved forcing, cells
  bool tangential_slip = true;  // the slip on the tangential force only (false: on every component)
};

struct ImmersedSphere {
  Eigen::Vector3d centre;  // interior coordinates (cell centres at i + 1/2)
  double radius;           // cells
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
};

class ImmersedSpheres {
 public:
  ImmersedSpheres(lbm::Fluid& fluid, const IbmParams& params);

  int add(const ImmersedSphere& s);
  std::size_t size() const { return spheres_.size(); }
  // Removes the spheres whose flag is set (map: old index -> new, -1 removed, order kept).
  void remove(const std::vector<int>& map);
  const ImmersedSphere& sphere(int i) const { return spheres_[i]; }
  // The rank that adds up sphere i's sums (the one whose block holds its centre).
  int owner(int i) const { return ranks_.owner_of(spheres_[i].centre); }
  // Moves sphere i (the support cells are gathered again at the next step if it moved).
  void set_motion(int i, const Eigen::Vector3d& centre, const Eigen::Vector3d& velocity,
                  const Eigen::Vector3d& omega);
  const IbmParams& params() const { return params_; }
  // Radius of sphere i's marker shell and of the sphere that holds all of its forcing (cells).
  double marker_radius(int i) const { return shapes_[i].marker_radius; }
  double forcing_radius(int i) const {
    return shapes_[i].marker_radius + 0.5 * kernels::delta_support(params_.kernel);
  }
  std::size_t markers() const { return pos_[0].size(); }

  // Bytes per padded cell (support flags, velocity scratch) and per sphere of the given radius
  // (markers with their kernel stencils, the sphere's support cells and moments), from the
  // element sizes of the arrays.
  static MemoryUse memory_use(double radius_cells, const IbmParams& params);
  // What it holds now (capacities), for the test of memory_use.
  double held_bytes() const;

  // One fluid step with the immersed-boundary forcing.
  void step(bool want_moments = false);
  // The forcing alone, for a Fluid::step hook of a caller that composes its own step.
  void forcing();

  // Force and torque (about the centre) of the fluid on sphere i in the last step:
  // minus the sum of the marker forces, F_p = -sum_m F_m dV (Breugem 2012, eq. 8; the inertia of
  // the fluid inside a moving sphere is added by the particle update, not here).
  Eigen::Vector3d force(int i) const { return force_[i]; }
  Eigen::Vector3d torque(int i) const { return torque_[i]; }
  // The marker force densities of the last step (x, y, z per marker, spheres in order): the next
  // step's starting guess, which a checkpoint holds so that a restart repeats the run bit for bit.
  // Distributed, every rank calls it: each holds the forces of its own markers.
  std::vector<double> marker_forces() const;
  void set_marker_forces(const std::vector<double>& f);
  // The last step's forcing solve (zero iterations with fixed sweeps), and all of them so far.
  const kernels::MarkerForcingResult& last_solve() const { return last_solve_; }
  struct ForcingStatistics {
    std::int64_t solves = 0, iterations = 0, unconverged = 0;
    int most_iterations = 0;
  };
  const ForcingStatistics& forcing_statistics() const { return statistics_; }
  // What a distributed run's forcing sent so far: bytes between neighbouring ranks (the moments
  // beyond the block, the ghost markers' values), the solve's exact sums reduced over all ranks,
  // and the spheres' load sums added up on their owners.
  std::int64_t bytes_to_neighbours() const { return ranks_.bytes_sent(); }
  std::int64_t sums_reduced() const { return sums_reduced_; }
  std::int64_t sums_by_owner() const { return sums_by_owner_; }

 private:
  void collect_support_cells();  // the stencils at the current positions and their union
  void take_local_markers();     // this rank's markers (all on one rank) into the solve's arrays
  kernels::Stencils stencils() {
    return {kernels::stencil_size(params_.kernel), stencil_count_.data(), stencil_cells_.data(),
            stencil_weights_.data(), stencil_axis_.data(), stencil_rows_.data(),
            stencil_crosses_x_face_.data()};
  }
  kernels::CellStencils cell_stencils() {
    return {cell_first_.data(), cell_marker_.data(), cell_weight_.data()};
  }
  void place_markers();
  void sweep_forcing(const kernels::Stencils& st, double* const j[3], double* F);

  lbm::Fluid& fluid_;
  IbmParams params_;
  MarkerRanks ranks_;
  std::vector<ImmersedSphere> spheres_;
  std::vector<SphereMarkers> shapes_;      // marker offsets per sphere
  std::vector<std::size_t> first_marker_;  // sphere s owns markers [first_[s], first_[s+1])
  std::array<std::vector<double>, 3> pos_, dF_;  // all markers, SoA (forces: of the local ones)
  std::vector<double> volume_;                   // all markers
  std::vector<std::uint8_t> owned_;              // all markers: whether this rank solves it
  // This rank's markers (ranks_.local()), in the arrays the solve works on: each one's sphere,
  // position, volume and force, and the solve's velocities, targets, residuals, directions
  std::vector<std::int32_t> local_sphere_;
  std::vector<double> local_volume_;
  std::array<std::vector<double>, 3> local_pos_, local_force_, u_;
  std::array<std::vector<double>, 3> target_, residual_, direction_;
  std::array<std::vector<double>, 3> normal_;  // unit outward normals, with tangential slip
  kernels::MarkerForcingResult last_solve_;
  ForcingStatistics statistics_;
  std::vector<Eigen::Vector3d> force_, torque_;
  // Kernel stencils of all markers, rebuilt when they move. Their cells are indices into the
  // support (not the grid): the forcing interpolates and spreads over compact arrays of the
  // support cells, which stay in cache, instead of full-grid fields, scattered over memory.
  std::vector<int> stencil_count_;
  std::vector<std::int64_t> stencil_cells_;
  std::vector<double> stencil_weights_;
  std::vector<double> stencil_axis_;         // [M][3 taps] 1-D weights
  std::vector<std::int32_t> stencil_rows_;   // [M][taps^2] the row form (kernels::find_rows)
  std::vector<std::uint8_t> stencil_crosses_x_face_;  // [M] kept listed (kernels::Stencils)
  // the stencils transposed, by support cell, for spreading (kernels::transpose_stencils)
  std::vector<std::int64_t> cell_first_;     // [N + 1]
  std::vector<std::int32_t> cell_marker_;    // [entries]
  std::vector<double> cell_weight_;          // [entries]
  std::vector<std::int64_t> cell_counts_;    // [threads][N] the transposition's scratch
  std::vector<double> packed_;               // [4 M] marker forces packed for spreading
  std::vector<std::int64_t> support_chunk_counts_;  // kernels::count_marked's chunk positions
  // cells of ranks_.grid() (the fluid's grid on one rank) that any local marker's kernel touches
  std::vector<std::int64_t> support_;
  std::vector<std::int32_t> support_index_;  // [its cells] -1, used by collect_support_cells
  std::vector<std::int64_t> support_ids_;    // [N] 0 .. N - 1: the support in its own arrays
  std::vector<double> rho_, j_[3];           // streamed moments at the support cells
  std::vector<double> scratch_;              // [N][3] + 1 velocity at the support cells
  std::vector<double> support_force_;        // [3][N] the forcing's force density there
  std::vector<double> support_factor_;       // [N] the forcing solve's 1 / (2 rho) there
  bool stale_ = true;                  // markers or support must be gathered again
  std::int64_t sums_reduced_ = 0, sums_by_owner_ = 0;  // (distributed runs)
};

}  // namespace cloglb::coupling
