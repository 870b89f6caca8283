#include "sim/outputs.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "io/hdf5_output.hpp"
#include "lbm/block_state.hpp"
#include "lbm/diagnostics.hpp"
#include "sim/fouling_diagnostics.hpp"
#include "sim/simulation.hpp"

namespace cloglb::sim {

bool HealthCheck::due(std::int64_t n, bool last) const {
  for (const Observer* o : guarded_)
    if (o->due(n, last)) return true;
  return false;
}

void HealthCheck::observe(std::int64_t) {
  check_ranks_agree();
  if (sim_.has_fluid()) {
    check_fluid();
    return;
  }
  check_particles_alone();
}

// Every rank holds and moves all particles, from the same inputs by the same operations: their
// states must have the same bits. A difference is a defect (a rank-dependent sum, different
// thread counts per rank), not a physical instability, and the run stops before it spreads.
void HealthCheck::check_ranks_agree() const {
  const parallel::Comm& comm = sim_.comm();
  if (comm.size() == 1 || !sim_.dem()) return;
  const auto& p = sim_.dem()->particles();
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over the positions' and velocities' bits
  for (const auto* field : {&p.position, &p.velocity})
    for (int d = 0; d < 3; ++d)
      for (const double x : (*field)[d]) {
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        hash = (hash ^ bits) * 1099511628211ull;
      }
  const auto h = std::int64_t(hash >> 1);
  if (comm.max(h) != comm.min(h))
    throw std::logic_error(
        "the ranks' particle states differ at step " + std::to_string(sim_.steps_done()) +
        " (every rank moves all particles and must hold the same bits: run every "
        "rank with the same OMP_NUM_THREADS)");
}

// A pure-DEM run: every position, velocity and spin finite, and every centre inside the box on
// its walled axes (a particle through a wall has tunnelled: the step was too long for its speed).
void HealthCheck::check_particles_alone() const {
  const dem::DemSystem& dem = *sim_.dem();
  const auto& p = dem.particles();
  const dem::Box& box = dem.config().box;
  const std::string at = " at step " + std::to_string(dem.steps_done()) + " (t = " +
                         std::to_string(sim_.time()) + " s)";
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.x(i).allFinite() || !p.v(i).allFinite() || !p.w(i).allFinite())
      throw InstabilityError("the DEM run went unstable: particle " + std::to_string(p.id[i]) +
                             " has a non-finite position, velocity or spin" + at +
                             "; lower dem.dt (cloglb check shows it against the Rayleigh time)");
    for (int a = 0; a < 3; ++a)
      if (!box.periodic[a] && (p.x(i)[a] < box.lo[a] - p.radius[i] ||
                               p.x(i)[a] > box.hi[a] + p.radius[i])) {
        char where[200];
        std::snprintf(where, sizeof where,
                      " left the box: its centre is at %.6g m along %c, the box spans [%.6g, %.6g] m",
                      p.x(i)[a], "xyz"[a], box.lo[a], box.hi[a]);
        throw InstabilityError("the DEM run went unstable: particle " + std::to_string(p.id[i]) +
                               where + at +
                               "; it passed through a wall: lower dem.dt (cloglb check judges v dt "
                               "against the radius)");
      }
  }
}

// Names the last checkpoint of this run or the one it restarted from, only if it exists.
std::string HealthCheck::last_good_checkpoint() const {
  const std::int64_t kept = sim_.last_checkpoint_step();
  const std::string& path = sim_.last_checkpoint_path();
  if (kept >= 0 && std::filesystem::exists(path))
    return " The last good checkpoint is " + path + " (step " + std::to_string(kept) + ").";
  if (sim_.case_config().output.checkpoint_interval > 0)
    return " No checkpoint was written before this step.";
  return " No checkpoint was written (set output.checkpoint_interval to keep one).";
}

void HealthCheck::check_fluid() const {
  const lbm::Fluid& fluid = sim_.fluid();
  const io::Case& c = sim_.case_config();
  const auto h = lbm::check_health(fluid);
  const std::string at = "cell (" + std::to_string(h.where[0]) + ", " + std::to_string(h.where[1]) +
                         ", " + std::to_string(h.where[2]) + ") at step " +
                         std::to_string(fluid.steps_done());
  const std::string keep = last_good_checkpoint();
  if (!h.finite)
    throw InstabilityError(
        "the run went unstable: non-finite " + h.field + " in " + at +
        ". Likely causes: tau too close to 0.5, Mach too high, or a force too strong; "
        "run `cloglb check` on the case." +
        keep);
  const double limit = c.run.max_mach / std::sqrt(3.0);
  if (const dem::DemSystem* dem = sim_.dem()) {
    const auto& p = dem->particles();
    const Units& u = sim_.setup().units;
    // the message is composed only for the particle that fails
    auto unstable = [&](std::size_t i, const std::string& what) {
      return InstabilityError(
          "the run went unstable: particle " + std::to_string(p.id[i]) + what + " at step " +
          std::to_string(fluid.steps_done()) +
          ". Likely causes: a DEM step too close to the Rayleigh time, a particle density ratio "
          "below 0.5, or a load (gravity, a feed velocity) that drives particles faster than the "
          "lattice resolves; run `cloglb check`." +
          keep);
    };
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!p.v(i).allFinite() || !p.x(i).allFinite())
        throw unstable(i, " has a non-finite position or velocity");
      // a particle faster than the fluid may move is a runaway of the coupling or the contacts
      const double lattice_speed = u.velocity_to_lattice(p.v(i).norm());
      if (lattice_speed > limit) {
        char where[160];
        std::snprintf(where, sizeof where, " at (%.4g, %.4g, %.4g) m moves at %.4g m/s (Mach %.3g)",
                      p.x(i).x(), p.x(i).y(), p.x(i).z(), p.v(i).norm(),
                      lattice_speed * std::sqrt(3.0));
        throw unstable(
            i, std::string(where) + ", above run.max_mach = " + std::to_string(c.run.max_mach));
      }
    }
  }
  if (h.max_speed > limit)
    throw InstabilityError("the run went unstable: lattice speed " + std::to_string(h.max_speed) +
                           " (Mach " + std::to_string(h.max_speed * std::sqrt(3.0)) + ") in " + at +
                           " exceeds run.max_mach = " + std::to_string(c.run.max_mach) +
                           ". Lower the velocity or dt, or refine dx." + keep);
}

WallClockInterval::WallClockInterval(double seconds) : seconds_(seconds) { reset(); }

static double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool WallClockInterval::elapsed() const {
  return seconds_ > 0 && steady_seconds() - last_ >= seconds_;
}

void WallClockInterval::reset() { last_ = steady_seconds(); }

namespace {
// "fluid_0000000100.vti"; a distributed grid's frame is the index of its pieces (.pvti), each
// piece the frame's name with the rank ("fluid_0000000100_3.vti").
std::string frame_name(const char* kind, std::int64_t step, bool pieces = false) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%010lld.%s", kind, (long long)step,
                std::string(kind) != "fluid" ? "vtp"
                : pieces                     ? "pvti"
                                             : "vti");
  return name;
}
std::string piece_name(std::int64_t step, int rank) {
  char name[64];
  std::snprintf(name, sizeof name, "fluid_%010lld_%d.vti", (long long)step, rank);
  return name;
}
}  // namespace

void VtkWriter::start(std::int64_t first) {
  if (every_ > 0 && first == 0) observe(0);  // the initial state (moments from initialize())
}

void VtkWriter::open_series() {
  const io::Case& c = sim_.case_config();
  const double dt = sim_.setup().units.dt();
  // a restart into another folder continues the series with the frames that are in this one
  auto earlier = [&](const char* kind) {
    std::vector<std::pair<double, std::string>> entries;
    for (const std::int64_t n : frame_steps_)
      for (const bool pieces : {false, true})  // written on one rank or on several
        if (std::filesystem::exists(sim_.output_path(frame_name(kind, n, pieces)))) {
          entries.emplace_back(double(n) * dt, frame_name(kind, n, pieces));
          break;
        }
    return entries;
  };
  if (sim_.has_fluid())
    fluid_series_ = std::make_unique<io::PvdSeries>(c.output.directory, "fluid", earlier("fluid"));
  particle_series_ =
      std::make_unique<io::PvdSeries>(c.output.directory, "particles", earlier("particles"));
  if (sim_.device() && sim_.comm().is_root())
    io::write_boxes_vtp(sim_.output_path("geometry.vtp"), sim_.device()->pillars);
}

void VtkWriter::observe(std::int64_t) {
  const io::Case& c = sim_.case_config();
  const double t = sim_.time();
  if (!particle_series_) open_series();
  const std::int64_t n = sim_.steps_done();
  const parallel::Comm& comm = sim_.comm();
  if (fluid_series_) {
    const io::FluidFields fields{c.output.vtk_velocity, c.output.vtk_pressure, c.output.vtk_flags};
    const Units& u = sim_.setup().units;
    if (comm.size() == 1) {
      const std::string name = frame_name("fluid", n);
      io::write_fluid_vti(sim_.output_path(name), sim_.fluid(), u, fields, t);
      fluid_series_->add(t, name);
    } else {
      io::write_fluid_vti(sim_.output_path(piece_name(n, comm.rank())), sim_.fluid(), u, fields, t);
      const parallel::Block b = sim_.fluid().block();
      const auto blocks = comm.gather(&b, sizeof b);
      if (comm.is_root()) {
        std::vector<io::FluidPiece> pieces;
        for (int r = 0; r < comm.size(); ++r) {
          parallel::Block rb;
          std::memcpy(&rb, blocks.at(r), sizeof rb);
          pieces.push_back({piece_name(n, r), rb.offset, rb.cells});
        }
        const std::string name = frame_name("fluid", n, true);
        io::write_fluid_pvti(sim_.output_path(name), pieces, c.domain.cells, u, fields);
        fluid_series_->add(t, name);
      }
    }
  }
  frame_steps_.push_back(n);
  if (!comm.is_root()) return;
  const std::string name = frame_name("particles", n);
  io::ParticleNotes notes;
  std::vector<int> state;
  if (fouling_) {
    const auto& m = fouling_->monitor();
    for (auto h : m.held_by()) state.push_back(int(h));
    notes = {&state, &m.cluster(), &m.deposited(), &m.mean_speed()};
  }
  io::write_particles_vtp(sim_.output_path(name), t,
                          sim_.dem() ? &sim_.dem()->particles() : nullptr, notes);
  particle_series_->add(t, name);
}

void VtkWriter::save_state(StateMap& s) const { s.integer["vtk/frame_steps"] = frame_steps_; }

void VtkWriter::restore_state(const StateMap& s) {
  frame_steps_ = s.get_integer("vtk/frame_steps");
  if (every_ > 0 && !frame_steps_.empty()) {
    open_series();
    if (!sim_.comm().is_root()) return;
    if (fluid_series_) fluid_series_->write();
    particle_series_->write();
  }
}

void VtkWriter::add_files_written(std::vector<std::string>& files) const {
  if (!particle_series_) return;
  if (fluid_series_) files.push_back("fluid.pvd");
  files.push_back("particles.pvd");
  if (sim_.device()) files.push_back("geometry.vtp");
}

void TrajectoryRecorder::start(std::int64_t first) {
  text_ = "time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s\n";
  if (every_ > 0 && first == 0) observe(0);
}

void TrajectoryRecorder::observe(std::int64_t) {
  const auto& p = sim_.dem()->particles();
  const double t = sim_.time();
  std::ostringstream row;
  row.precision(12);
  for (std::size_t i = 0; i < p.size(); ++i) {
    row << t << ',' << p.id[i];
    for (const auto* a : {&p.position, &p.velocity, &p.omega})
      for (int d = 0; d < 3; ++d) row << ',' << (*a)[d][i];
    row << '\n';
  }
  text_ += row.str();
  if (flush_.elapsed()) write();
}

void TrajectoryRecorder::write() {
  flush_.reset();
  if (every_ <= 0 || !sim_.case_config().output.csv) return;
  if (!sim_.comm().is_root()) return;  // every rank holds the same particles
  io::write_atomically(sim_.output_path("trajectories.csv"), [&](std::ostream& os) { os << text_; });
  written_ = true;
}

void TrajectoryRecorder::add_files_written(std::vector<std::string>& files) const {
  if (written_) files.push_back("trajectories.csv");
}

void CheckpointWriter::observe(std::int64_t) {
  const double started = steady_seconds();
  const io::Case& c = sim_.case_config();
  const Units& u = sim_.setup().units;
  io::CheckpointData cp;
  cp.attrs = {c.name, u.dx(), u.dt()};
  cp.step = sim_.steps_done();
  cp.cells = c.domain.cells;
  cp.single_precision = c.lbm.precision == lbm::Precision::float32;
  if (cp.single_precision)
    cp.populations32 = lbm::gather_state<float>(sim_.fluid());
  else
    cp.populations64 = lbm::gather_state<double>(sim_.fluid());
  gather_seconds_ += steady_seconds() - started;
  const std::string path = sim_.output_path("checkpoint.h5");
  sim_.save_state(cp.state);  // on every rank: the immersed boundary's forces are gathered
  if (sim_.comm().is_root()) {
    cp.diagnostics = sim_.diagnostics();
    io::write_checkpoint(path, cp);
  }
  sim_.set_last_checkpoint(cp.step, path);
  written_ = true;
  ++count_;
  seconds_ += steady_seconds() - started;
}

void CheckpointWriter::add_files_written(std::vector<std::string>& files) const {
  if (written_) files.push_back("checkpoint.h5");
}

void DataFiles::write() {
  flush_.reset();
  if (!sim_.comm().is_root()) return;  // every rank holds the same rows
  const io::Case& c = sim_.case_config();
  const Units& u = sim_.setup().units;
  io::TimeSeries events;
  std::vector<io::NamedTable> tables;
  std::vector<std::string> written;
  if (fouling_) {
    events = fouling_->event_table();
    tables.push_back({"events", &events, fouling_->summary()});
    if (c.output.csv) {
      io::write_csv(sim_.output_path("events.csv"), events);
      written.push_back("events.csv");
    }
  }
  if (c.output.hdf5) {
    io::write_run_data(sim_.output_path("run.h5"), sim_.diagnostics(), {c.name, u.dx(), u.dt()},
                       tables);
    written.push_back("run.h5");
  }
  if (c.output.csv) {
    io::write_csv(sim_.output_path("diagnostics.csv"), sim_.diagnostics());
    written.push_back("diagnostics.csv");
  }
  written_ = written;
}

void DataFiles::add_files_written(std::vector<std::string>& files) const {
  files.insert(files.end(), written_.begin(), written_.end());
}

void ProgressLine::observe(std::int64_t n) {
  if (sim_.comm().is_root()) progress_->update(n - first_);
}

void ProgressLine::start(std::int64_t first) {
  first_ = first;
  progress_ = std::make_unique<Progress>(sim_.setup().steps - first, sim_.setup().units.dt(), work_,
                                         sim_.case_config().run.progress_every_s, unit_);
}

}  // namespace cloglb::sim
