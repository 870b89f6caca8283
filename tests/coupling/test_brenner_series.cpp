// The Brenner (1961) series the approach tests compare with (support/sphere_approach.hpp,
// validation::brenner) against the tabulated values in validation/reference/
// brenner_1961_sphere_wall.csv (Brenner, Chem. Eng. Sci. 16:242; tolerance: half a unit of the
// table's last digit), and its lubrication limit a/delta + (1/5) ln(a/delta) + 0.971 (Cox &
// Brenner 1967): within 0.1% for delta/a <= 0.05, the error falling towards smaller gaps (its
// next term is O(delta ln delta)).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/reference_table.hpp"
#include "support/sphere_approach.hpp"

namespace cloglb {
namespace {

TEST(BrennerSeries, MatchesTheReferenceTable) {
  const auto rows = testing::reference_rows("brenner_1961_sphere_wall.csv");
  ASSERT_GE(rows.size(), 5u);
  for (const auto& r : rows) {
    const double delta = std::stod(r[0]), lambda = std::stod(r[1]);
    // the table's last digit
    const std::size_t point = r[1].find('.');
    const int decimals = point == std::string::npos ? 0 : int(r[1].size() - point - 1);
    EXPECT_NEAR(validation::brenner(delta, true), lambda, 0.5 * std::pow(10.0, -decimals) + 1e-12)
        << "delta/a " << delta;
  }
}

TEST(BrennerSeries, TendsToTheLubricationLimit) {
  double previous = 1;
  for (double delta : {0.05, 0.02, 0.01, 0.005, 0.002}) {
    const double limit = 1 / delta + 0.2 * std::log(1 / delta) + 0.971;
    const double error = std::abs(validation::brenner(delta, true) / limit - 1);
    EXPECT_LT(error, 1e-3) << "delta/a " << delta;
    EXPECT_LT(error, previous) << "delta/a " << delta;
    previous = error;
  }
}

}  // namespace
}  // namespace cloglb
