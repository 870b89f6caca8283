// Unit strings in case files: values against the SI definitions (BIPM SI Brochure, 9th ed.).
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/quantity.hpp"

namespace cloglb {
namespace {

TEST(Quantity, ParsesCommonUnits) {
  struct Case {
    const char* text;
    double si;
    Dimension d;
  };
  const Case cases[] = {
      {"4.5 mm/s", 4.5e-3, dim::velocity},
      {"1e-6 m^2/s", 1e-6, dim::kinematic_viscosity},
      {"1000 kg/m^3", 1000, dim::density},
      {"0.1 M", 100, dim::concentration},
      {"-37 mV", -0.037, dim::voltage},
      {"1.4e-20 J", 1.4e-20, dim::energy},
      {"1 mPa*s", 1e-3, dim::dynamic_viscosity},
      {"5um", 5e-6, dim::length},
      {"2 m s^-1", 2, dim::velocity},
      {"3 Pa/m", 3, dim::force_density},
      {"0.25 us", 0.25e-6, dim::time},
      {"298.15 K", 298.15, dim::temperature},
      {"7", 7, dim::none},
      {"1 g/mL", 1000, dim::density},
  };
  for (const auto& c : cases) {
    const Quantity q = parse_quantity(c.text);
    EXPECT_NEAR(q.value_si, c.si, 1e-12 * std::abs(c.si)) << c.text;
    EXPECT_EQ(q.dimension, c.d) << c.text << " parsed as " << q.dimension.str();
  }
}

TEST(Quantity, RejectsMalformedText) {
  for (const char* bad : {"mm/s", "4.5 furlong", "4.5 m^", "4.5 /s", "nan m", "4.5 m^x"})
    EXPECT_THROW(parse_quantity(bad), std::invalid_argument) << bad;
}

TEST(Quantity, DescribesDimensions) {
  EXPECT_EQ(describe(dim::velocity), "a velocity (m/s)");
  EXPECT_EQ(describe(dim::length.pow(4)), "a quantity in m^4");
}

}  // namespace
}  // namespace cloglb
