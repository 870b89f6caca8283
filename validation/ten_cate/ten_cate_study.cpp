// ten Cate et al. (2002) settling sphere, E1-E4, at the resolutions given on the command line:
// writes one CSV trajectory per case and resolution into DIR and prints a summary line each.
//   build/release/validation/ten_cate/ten_cate_study DIR 8 12
// validation/ten_cate/run.py runs it and writes report.md and trajectories.png.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "support/settling_sphere.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: ten_cate_study DIR CELLS_PER_DIAMETER...\n");
    return 2;
  }
  const std::string dir = argv[1];
  for (int k = 2; k < argc; ++k) {
    const double D = std::atof(argv[k]);
    for (const auto& c : cloglb::validation::kTenCate) {
      const auto r = cloglb::validation::settle(c, D);
      const std::string path = dir + "/" + c.name + "_D" + argv[k] + ".csv";
      std::FILE* f = std::fopen(path.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        return 5;
      }
      std::fprintf(f, "t_s,height_m,settling_velocity_m_s\n");
      for (const auto& p : r.trajectory)
        std::fprintf(f, "%.6e,%.6e,%.6e\n", p.t, p.height, p.velocity);
      std::fclose(f);
      std::printf("%s,%g,%d,%d,%.4f,%d,%.6f,%.6f,%.4e\n", c.name, D, r.nx, r.nz, r.tau, r.substeps,
                  r.u_max, c.u_max_ref, r.seconds_per_step);
      std::fflush(stdout);
    }
  }
  return 0;
}
