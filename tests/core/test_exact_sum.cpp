// ExactSum (src/core/exact_sum.hpp) against Python's math.fsum, which rounds the exact sum once
// (Shewchuk's algorithm): the reference values below are its results, as hexadecimal doubles.
// Tolerance: none, in any order of the terms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/exact_sum.hpp"
#include "core/fixed_sum.hpp"

using cloglb::ExactSum;
using cloglb::FixedSum;

namespace {

// sin(i) 10^(i mod 40 - 20): forty decades, both signs
std::vector<double> terms() {
  std::vector<double> xs;
  for (int i = 0; i < 2000; ++i) xs.push_back(std::sin(double(i)) * std::pow(10.0, i % 40 - 20));
  return xs;
}

double sum_of(const std::vector<double>& xs) {
  ExactSum s;
  for (double x : xs) s.add(x);
  return s.value();
}

}  // namespace

TEST(ExactSum, MatchesFsumInAnyOrder) {
  std::vector<double> xs = terms();
  const double fsum = 0x1.c7496fbd96082p+62;  // math.fsum; the naive sum gives ...074p+62
  EXPECT_EQ(sum_of(xs), fsum);
  std::reverse(xs.begin(), xs.end());
  EXPECT_EQ(sum_of(xs), fsum);
  std::mt19937 rng(7);
  std::shuffle(xs.begin(), xs.end(), rng);
  EXPECT_EQ(sum_of(xs), fsum);
  // split in two sums and merged, as the ranks of a run do
  ExactSum a, b;
  for (std::size_t i = 0; i < xs.size(); ++i) (i % 3 ? a : b).add(xs[i]);
  a += b;
  EXPECT_EQ(a.value(), fsum);
  for (double& x : xs) x = -x;
  EXPECT_EQ(sum_of(xs), -fsum);
}

TEST(ExactSum, CancelsWithoutLoss) {
  EXPECT_EQ(sum_of({1e300, 1.0, -1e300, 0x1p-1074, 3 * 0x1p-1074, -1e-310}), 1.0);
  EXPECT_EQ(sum_of({0.1, 0.2, -0.3}), 0x1p-55);  // math.fsum; the naive sum gives 0x1p-54
  EXPECT_EQ(sum_of({}), 0.0);
  EXPECT_EQ(sum_of({5e-324, -5e-324}), 0.0);
}

TEST(ExactSum, RoundsTiesToEvenAndBreaksThemWithTheRest) {
  const double big = 0x1p53;
  EXPECT_EQ(sum_of({big, 1.0}), big);                 // a tie: to the even neighbour
  EXPECT_EQ(sum_of({big, 1.0, 0x1p-60}), big + 2.0);  // just above the tie: up
  EXPECT_EQ(sum_of({big, 1.0, -0x1p-60}), big);       // just below: down
  EXPECT_EQ(sum_of({big + 2.0, 1.0}), big + 4.0);     // a tie above an odd mantissa: up
}

TEST(ExactSum, CarriesNonFiniteTerms) {
  EXPECT_EQ(sum_of({1.0, std::numeric_limits<double>::infinity()}),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(sum_of({1.0, std::nan("")})));
}

// FixedSum: each term truncated towards zero at 2^-80, then summed exactly. Reference: the exact
// sum (ExactSum) of the terms truncated by hand (std::trunc of x 2^80, exact for these
// magnitudes, over 2^80); tolerance: none. Its value must not depend on the order or on a split.
TEST(FixedSum, IsTheExactSumOfTheTruncatedTermsInAnyOrder) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> xs;
  for (int i = 0; i < 2000; ++i) xs.push_back(unit(rng) * std::pow(10.0, (i % 30) - 25));
  xs.push_back(4e6);  // near the bound, 2^23
  xs.push_back(-3e-24);  // a few units of 2^-80
  ExactSum truncated;
  for (double x : xs) truncated.add(std::ldexp(std::trunc(std::ldexp(x, 80)), -80));
  auto fixed_sum = [](const std::vector<double>& v) {
    FixedSum s;
    for (double x : v) s.add(x);
    return s.value();
  };
  EXPECT_EQ(fixed_sum(xs), truncated.value());
  std::shuffle(xs.begin(), xs.end(), rng);
  EXPECT_EQ(fixed_sum(xs), truncated.value());
  FixedSum a, b;
  for (std::size_t i = 0; i < xs.size(); ++i) (i % 3 ? a : b).add(xs[i]);
  ExactSum merged = a.exact();
  merged += b.exact();
  EXPECT_EQ(merged.value(), truncated.value());
}

TEST(FixedSum, TermsBelowItsResolutionVanishAndOutOfRangeOnesMakeItNaN) {
  FixedSum tiny;
  tiny.add(1e-30);
  tiny.add(-0x1p-81);
  EXPECT_EQ(tiny.value(), 0.0);
  FixedSum big;
  big.add(1.0);
  big.add(1e7);  // beyond 2^23
  EXPECT_TRUE(std::isnan(big.value()));
  FixedSum nan;
  nan.add(std::nan(""));
  EXPECT_TRUE(std::isnan(nan.value()));
}
