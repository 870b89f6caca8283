// Chooses the slip length of the solved immersed-boundary forcing (coupling::kMarkerSlipLengthCells):
// for each candidate b the retraction is first recalibrated (simple cubic arrays c = 0.064 and
// 0.216 against Zick & Homsy, one position, secant), then the static approaches of
// tests/support/sphere_approach.hpp at 8 cells per diameter, the immersed boundary alone, give the
// resolved resistance of a sphere-wall gap and of two equal spheres whose symmetry plane lies on
// a cell face or on a row of cell centres, in the difference form from h_ref = a/2 (the box's
// drag cancels): lambda_B(h_ref) + lambda_IBM(h) - lambda_IBM(h_ref). The criterion: the smallest
// b for which the resolved part stays below the law at every gap in both alignments and the
// sphere-wall case (the correction only adds) and the two alignments differ by less than 2% of the
// law (a fifth of the approaches' tolerance: no correction can remove an error that depends on the
// grid's alignment). Writes a Markdown report:
//   build/release/validation/lubrication/slip_length_scan > validation/lubrication/slip_length.md
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/random_array.hpp"
#include "support/sphere_approach.hpp"

using namespace cloglb;

namespace {

constexpr double kA = 4.0;  // 8 cells per diameter
const std::vector<double> kGaps = {0.5, 0.25, 0.1, 0.05, 0.02};  // h/a; the first is h_ref
const double kSlipLengths[] = {0.0, 0.005, 0.01, 0.02};

double array_error(double retraction, double b) {
  validation::Numerics n;
  n.forcing_iterations = 0;
  n.retraction = retraction;
  n.slip_length = b;
  const Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  const double e1 = validation::cubic_array_drag(0.064, 2 * kA, centre, 1.0, n).F_mean / 2.810 - 1;
  const double e2 = validation::cubic_array_drag(0.216, 2 * kA, centre, 1.0, n).F_mean / 7.442 - 1;
  return 0.5 * (e1 + e2);
}

double calibrate_retraction(double b) {
  double r0 = 0.5, r1 = 0.3, e0 = array_error(r0, b), e1 = array_error(r1, b);
  for (int k = 0; k < 5 && std::abs(e1) > 2e-4; ++k) {
    const double r = r1 - e1 * (r1 - r0) / (e1 - e0);
    r0 = r1, e0 = e1, r1 = r, e1 = array_error(r1, b);
  }
  return r1;
}

// resolved resistance over the law at each gap below h_ref, difference form
std::vector<double> resolved(bool wall, double retraction, double b, double shift) {
  validation::Numerics n;
  n.forcing_iterations = 0;
  n.retraction = retraction;
  n.slip_length = b;
  n.lubrication = false;
  const auto r = validation::approach(wall, kGaps, kA, 0.0, n, validation::kApproachTau, shift);
  std::vector<double> out;
  for (std::size_t i = 1; i < r.size(); ++i)
    out.push_back((r[0].reference + r[i].lambda_ibm - r[0].lambda_ibm) / r[i].reference);
  return out;
}

}  // namespace

int main() {
  const auto t0 = std::chrono::steady_clock::now();
  std::printf("# The slip length of the solved forcing\n\n");
  std::printf(
      "Command: `build/release/validation/lubrication/slip_length_scan > "
      "validation/lubrication/slip_length.md` (release build, 2 threads, this project's 2-core "
      "machine).\n\n");
  std::printf(
      "Static approaches at 8 cells per diameter (TRT tau = 1, Roma's kernel, the forcing solved, "
      "the immersed boundary alone; tests/support/sphere_approach.hpp), for each slip length b with "
      "its own retraction (cubic arrays c = 0.064 and 0.216 against Zick & Homsy, the sphere in the "
      "box's middle). Entries: resolved resistance over Brenner's (1961) law in the difference form "
      "from h_ref = a/2, lambda_B(a/2) + lambda_IBM(h) - lambda_IBM(a/2); the pair's symmetry plane "
      "on a cell face or on a row of cell centres; *spread* = the two alignments' difference over "
      "the law. Criterion: the smallest b whose resolved part stays below the law at every gap in "
      "all three cases (the correction only adds) and whose spread stays below 2%% of the law (a "
      "fifth of the approaches' tolerance: no correction removes an alignment-dependent error).\n\n");
  std::printf("| b (cells) | retraction | case |");
  for (std::size_t i = 1; i < kGaps.size(); ++i) std::printf(" h/a = %.2f |", kGaps[i]);
  std::printf("\n|---|---|---|");
  for (std::size_t i = 1; i < kGaps.size(); ++i) std::printf("---|");
  std::printf("\n");
  double chosen = -1;
  for (double b : kSlipLengths) {
    const double retraction = calibrate_retraction(b);
    const auto wall = resolved(true, retraction, b, 0.0);
    const auto face = resolved(false, retraction, b, 0.0);
    const auto centre = resolved(false, retraction, b, 0.5);
    double worst_spread = 0, worst_ratio = 0;
    auto row = [&](const char* name, const std::vector<double>& v) {
      std::printf("| %.3f | %.3f | %s |", b, retraction, name);
      for (double x : v) std::printf(" %.3f |", x);
      std::printf("\n");
    };
    row("sphere-wall", wall);
    row("pair, plane on a face", face);
    row("pair, plane on centres", centre);
    std::printf("| %.3f | | spread |", b);
    for (std::size_t i = 0; i < face.size(); ++i) {
      const double spread = std::abs(face[i] - centre[i]);
      worst_spread = std::max(worst_spread, spread);
      worst_ratio = std::max({worst_ratio, wall[i], face[i], centre[i]});
      std::printf(" %.2f%% |", 100 * spread);
    }
    std::printf("\n");
    std::fflush(stdout);
    if (chosen < 0 && worst_spread < 0.02 && worst_ratio <= 1.0) chosen = b;
  }
  if (chosen >= 0)
    std::printf("\nThe criterion picks **b = %.3f cells** (the code's constant: %.3f).\n", chosen,
                coupling::kMarkerSlipLengthCells);
  else
    std::printf("\nNo candidate meets the criterion.\n");
  std::printf("\nTotal wall time %.0f s.\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
