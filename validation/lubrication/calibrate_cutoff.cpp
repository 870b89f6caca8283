// Calibrates the lubrication cutoff h_c (cells): the gap below which the resolved gap flow stops
// growing as 1/h and the correction (coupling/lubrication.hpp) adds the law's difference between
// h and h_c. Calibrated on the sphere-wall approach at 8 cells per diameter with the immersed
// boundary alone: the cutoff minimises the squared relative error against Brenner (1961) at
// h/a = 0.25, 0.1, 0.05, 0.02, 0.01 of
//   lambda(h) = lambda_B(h_ref) + [lambda_IBM(h) - lambda_IBM(h_ref)] + dlambda_lub(h; h_c),
// h_ref = a/2 (two cells, above any cutoff considered): the box's drag cancels in the difference,
// so no offset is fitted. Writes the constant the code uses and a Markdown report:
//   build/release/validation/lubrication/calibrate_cutoff
//     src/coupling/calibrated_lubrication_cutoff.hpp > validation/lubrication/calibration.md
// Independent of it: the two-sphere approach (tests/coupling/
// test_lubrication_approach.cpp) and the driven approaches at 12 and 16 cells per diameter
// (validation/approach).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/sphere_approach.hpp"

using namespace cloglb;

namespace {

constexpr double kA = 4.0;  // 8 cells per diameter
const std::vector<double> kGaps = {0.5, 0.25, 0.1, 0.05, 0.02, 0.01};  // h/a; the first is h_ref

// lambda_lub(h) - lambda_lub's contribution at the cutoff, normalised like lambda
double correction(double h_over_a, double cutoff_cells, double tau) {
  const double nu = (tau - 0.5) / 3.0;
  const auto lub = coupling::lubrication_params(true, nu, 1.0, kA, cutoff_cells);
  return coupling::lubrication_resistance(h_over_a * kA, kA, 0.0, lub).normal /
         (6 * M_PI * nu * kA);
}

std::vector<double> errors(const std::vector<validation::Approach>& r, double cutoff, double tau) {
  std::vector<double> e;
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double lambda = r[0].reference + (r[i].lambda_ibm - r[0].lambda_ibm) +
                          correction(r[i].gap_over_a, cutoff, tau);
    e.push_back(lambda / r[i].reference - 1);
  }
  return e;
}

double cost(const std::vector<validation::Approach>& r, double cutoff) {
  double s = 0;
  for (double e : errors(r, cutoff, validation::kApproachTau)) s += e * e;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s HEADER > REPORT.md\n", argv[0]);
    return 2;
  }
  const auto t0 = std::chrono::steady_clock::now();
  validation::Numerics bare;
  bare.lubrication = false;
  bare.forcing_iterations = 0;  // solved
  const auto r = validation::approach(true, kGaps, kA, 0.0, bare);
  // golden-section search on [0.02, 2] cells (h_ref = 2 cells)
  double lo = 0.02, hi = 2.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  while (hi - lo > 1e-4) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (cost(r, x1) < cost(r, x2))
      hi = x2;
    else
      lo = x1;
  }
  const double cutoff = std::round(0.5 * (lo + hi) * 1000) / 1000;
  // the window of cutoffs that keeps every calibration gap within 10%
  double window[2] = {1e9, -1e9};
  for (double c = 0.02; c <= 2.0; c += 0.001) {
    bool ok = true;
    for (double e : errors(r, c, validation::kApproachTau)) ok = ok && std::abs(e) <= 0.10;
    if (ok) window[0] = std::min(window[0], c), window[1] = std::max(window[1], c);
  }
  std::printf("# Calibration of the lubrication cutoff\n\n");
  std::printf(
      "Command: `build/release/validation/lubrication/calibrate_cutoff "
      "src/coupling/calibrated_lubrication_cutoff.hpp > validation/lubrication/calibration.md` "
      "(release build, 2 threads, this project's 2-core machine).\n\n");
  std::printf(
      "A sphere of 8 cells per diameter held at each gap from a plane wall with the approach "
      "velocity on its surface (steady Stokes flow, Re = 0.02, TRT tau = %.1f, Roma's kernel, the "
      "forcing solved with the markers' slip length of %.3f cells, the calibrated retraction; box 48 x 48 x 80 cells, periodic sideways), the "
      "immersed boundary alone; against Brenner (1961). The correction's cutoff minimises the "
      "squared relative error at h/a = 0.25 ... 0.01 of lambda_B(h_ref) + [lambda_IBM(h) - "
      "lambda_IBM(h_ref)] + dlambda_lub(h; h_c), h_ref = a/2 (two cells): the box's drag cancels in the "
      "difference (no fitted offset). Calibrated by: this case. Validated by (independent of it): "
      "the two equal spheres (`build/release/tests/coupling/test_lubrication_approach "
      "--gtest_also_run_disabled_tests --gtest_filter='*SolvedForcing*'`) and the driven "
      "approaches at 12 and 16 cells per diameter (validation/approach).\n\n",
      validation::kApproachTau, coupling::kMarkerSlipLengthCells);
  if (window[0] <= window[1])
    std::printf("**h_c = %.3f cells**; every calibration gap stays within 10%% for h_c in [%.3f, "
                "%.3f].\n\n",
                cutoff, window[0], window[1]);
  else
    std::printf("**h_c = %.3f cells**; no cutoff keeps every calibration gap within 10%%.\n\n",
                cutoff);
  std::printf("| h/a | Brenner | IBM only (difference form) | error | with the correction | error |\n");
  std::printf("|---|---|---|---|---|---|\n");
  const auto e = errors(r, cutoff, validation::kApproachTau);
  for (std::size_t i = 1; i < r.size(); ++i) {
    const double ibm = r[0].reference + r[i].lambda_ibm - r[0].lambda_ibm;
    std::printf("| %.2f | %.3f | %.3f | %+.1f%% | %.3f | %+.1f%% |\n", r[i].gap_over_a,
                r[i].reference, ibm, 100 * (ibm / r[i].reference - 1),
                (1 + e[i - 1]) * r[i].reference, 100 * e[i - 1]);
  }
  std::printf("\nThe same case at other relaxation times with h_c = %.3f (not recalibrated):\n\n",
              cutoff);
  std::printf("| tau | h/a = 0.25 | 0.1 | 0.05 | 0.02 | 0.01 |\n|---|---|---|---|---|---|\n");
  for (double tau : {0.8, 2.0}) {
    const auto rt = validation::approach(true, kGaps, kA, 0.0, bare, tau);
    std::printf("| %.1f |", tau);
    for (double x : errors(rt, cutoff, tau)) std::printf(" %+.1f%% |", 100 * x);
    std::printf("\n");
    std::fflush(stdout);
  }
  FILE* out = std::fopen(argv[1], "w");
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  std::fprintf(out,
               "#pragma once\n// Written by validation/lubrication/calibrate_cutoff (its report: "
               "validation/lubrication/calibration.md);\n// do not edit. The lubrication cutoff "
               "h_c in cells, Roma's kernel, forcing solved with the markers' slip\n// length, calibrated retraction.\n"
               "namespace cloglb::coupling {\ninline constexpr double kSolvedForcingCutoffCells = "
               "%.3f;\n}  // namespace cloglb::coupling\n",
               cutoff);
  std::fclose(out);
  std::printf("\nTotal wall time %.0f s.\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
