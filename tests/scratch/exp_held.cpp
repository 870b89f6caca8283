// scratch: moving sphere onto a held sphere (velocity 0) in a periodic cube of W a, static
#include <cstdio>
#include <cstdlib>
#include "support/sphere_approach.hpp"
using namespace cloglb;
int main(int argc, char** argv) {
  const int n = std::getenv("N") ? std::atoi(std::getenv("N")) : 8;
  const int iters = std::getenv("ITER") ? std::atoi(std::getenv("ITER")) : 0;
  const double W = std::getenv("W") ? std::atof(std::getenv("W")) : 8;
  const double a = 0.5 * n, tau = 1.0, nu = (tau - 0.5) / 3.0;
  lbm::FluidConfig cfg;
  const int L = int(W * a);
  cfg.cells = {L, L, L};
  cfg.collision.tau = tau;
  lbm::Fluid fluid(cfg);
  fluid.initialize([](int, int, int, double&, double*) {});
  coupling::IbmParams p; p.iterations = iters;
  coupling::ImmersedSpheres ibm(fluid, p);
  const double V = validation::kApproachSpeed;
  const double x0 = 0.5 * L + 0.3, y0 = 0.5 * L + 0.2, z1 = 0.5 * L - a;
  ibm.add({{x0, y0, z1 + 2.5 * a}, a, {0, 0, -V}});
  ibm.add({{x0, y0, z1}, a});
  for (int i = 1; i < argc; ++i) {
    const double h = std::atof(argv[i]);
    ibm.set_motion(0, {x0, y0, z1 + (2 + h) * a}, {0, 0, -V}, Eigen::Vector3d::Zero());
    const double F = validation::steady_normal_force(ibm);
    const double F2 = ibm.force(1).z();
    std::printf("h/a %.3f lambda %.4f  held-sphere force / moving %.4f\n", h, F / (6 * M_PI * nu * a * V), F2 / F);
    std::fflush(stdout);
  }
}
