#include "app/dlvo_command.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "analysis/dlvo_wells.hpp"
#include "core/error.hpp"
#include "dem/dlvo.hpp"
#include "io/case.hpp"
#include "io/hdf5_output.hpp"
#include "io/output_files.hpp"
#include "io/output_lock.hpp"

namespace cloglb::app {

namespace {

// The study's Figure 3 is drawn by plot_dlvo.py beside the binary (installed or in the build tree).
std::string plot_script() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  for (const char* rel : {"plot_dlvo.py", "../share/cloglb/plot_dlvo.py"}) {
    const auto p = exe.parent_path() / rel;
    if (!ec && std::filesystem::exists(p)) return p.string();
  }
  throw IoError(
      "the profiles are written, but the PNG could not be made: plot_dlvo.py is neither beside "
      "the cloglb binary nor in ../share/cloglb (reinstall, or run from the build tree)");
}

}  // namespace

int dlvo_command(const std::string& path, const std::vector<std::string>& sets, std::string out) {
  const io::Case c = io::load_case(path, sets);
  if (!c.particles)
    throw CaseError(
        c.file + ": no [particles] section: the DLVO profiles need particle and wall properties");
  if (out.empty()) out = c.output.directory;
  io::prepare_output_directory(out);
  const io::OutputLock lock(out);
  const dem::DemConfig cfg = io::dem_config(*c.particles);
  const double r = c.particles->radius, kT = dem::kBoltzmann * c.particles->temperature;

  io::TimeSeries t;
  t.columns = {"gap_m",      "energy_pp_J",  "force_pp_N",  "energy_pw_J",
               "force_pw_N", "energy_pp_kT", "energy_pw_kT"};
  t.units = {"m", "J", "N", "J", "N", "kT", "kT"};
  std::vector<double> gap, epp, epw;
  for (double D = 0.1e-9; D <= 20e-9 * (1 + 1e-12); D += 0.005e-9) {
    const auto pp = dem::dlvo_sphere_sphere(D, r, r, cfg.dlvo_pp),
               pw = dem::dlvo_sphere_wall(D, r, cfg.dlvo_pw);
    t.add({D, pp.energy, pp.force, pw.energy, pw.force, pp.energy / kT, pw.energy / kT});
    gap.push_back(D);
    epp.push_back(pp.energy / kT);
    epw.push_back(pw.energy / kT);
  }
  const auto fs = [](const analysis::DlvoWells& f) {
    char b[160];
    std::snprintf(b, sizeof b, "barrier %.1f kT at %.3f nm, secondary minimum %.1f kT at %.3f nm",
                  f.barrier, f.barrier_gap * 1e9, f.secondary, f.secondary_gap * 1e9);
    return std::string(b);
  };
  // energies in kT: the wells' outer edge is where the energy rises above -1 kT
  const auto pp = analysis::find_wells(gap, epp, 1.0), pw = analysis::find_wells(gap, epw, 1.0);
  std::printf("DLVO of %s (r = %.3g m, 1/kappa = %.4g nm, Z_pp = %.4g J/m, Z_pw = %.4g J/m)\n",
              c.name.c_str(), r, 1e9 / cfg.dlvo_pp.kappa, cfg.dlvo_pp.Z, cfg.dlvo_pw.Z);
  std::printf("  particle-particle: %s\n  particle-wall:     %s\n", fs(pp).c_str(), fs(pw).c_str());
  const auto file = [&](const char* f) { return (std::filesystem::path(out) / f).string(); };
  io::write_csv(file("dlvo_profiles.csv"), t);
  io::write_run_data(file("dlvo_profiles.h5"), t, {c.name, 0, 0});
  // the figure: matplotlib through Debian's python3, as the validation scripts do
  const std::string script = plot_script();
  char marks[256];
  std::snprintf(marks, sizeof marks, "%.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g", pp.barrier_gap,
                pp.barrier, pp.secondary_gap, pp.secondary, pw.barrier_gap, pw.barrier,
                pw.secondary_gap, pw.secondary);
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + file("dlvo_profiles.csv") +
                          "' '" + file("dlvo_profiles.png") + "' " + marks;
  if (std::system(cmd.c_str()) != 0)
    throw IoError(
        "the profiles are written, but the PNG could not be made: `" + cmd +
        "` failed (it needs /usr/bin/python3 with matplotlib: apt-get install python3-matplotlib)");
  std::printf("wrote %s, %s and %s\n", file("dlvo_profiles.csv").c_str(),
              file("dlvo_profiles.h5").c_str(), file("dlvo_profiles.png").c_str());
  return 0;
}

}  // namespace cloglb::app
