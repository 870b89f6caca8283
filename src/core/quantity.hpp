#pragma once
// Physical quantities written with units in case files, e.g. "4.5 mm/s", "1e-6 m^2/s", "0.1 M".
// A quantity is parsed to its SI value and its dimension; the caller states which dimension it
// expects, so "4.5 mm" where a velocity belongs is an error, not a silent 1000x mistake.
#include <array>
#include <string>
#include <string_view>

namespace cloglb {

// Exponents of the SI base units: m, kg, s, K, mol, A.
struct Dimension {
  std::array<int, 6> e{};
  bool operator==(const Dimension&) const = default;
  Dimension operator*(const Dimension& o) const;
  Dimension pow(int n) const;
  std::string str() const;  // e.g. "m s^-1", or "1" for dimensionless
};

namespace dim {
inline constexpr Dimension none{};
inline constexpr Dimension length{{1, 0, 0, 0, 0, 0}};
inline constexpr Dimension mass{{0, 1, 0, 0, 0, 0}};
inline constexpr Dimension time{{0, 0, 1, 0, 0, 0}};
inline constexpr Dimension temperature{{0, 0, 0, 1, 0, 0}};
inline constexpr Dimension velocity{{1, 0, -1, 0, 0, 0}};
inline constexpr Dimension density{{-3, 1, 0, 0, 0, 0}};
inline constexpr Dimension kinematic_viscosity{{2, 0, -1, 0, 0, 0}};
inline constexpr Dimension dynamic_viscosity{{-1, 1, -1, 0, 0, 0}};
inline constexpr Dimension pressure{{-1, 1, -2, 0, 0, 0}};
inline constexpr Dimension force_density{{-2, 1, -2, 0, 0, 0}};  // N/m^3 = Pa/m
inline constexpr Dimension acceleration{{1, 0, -2, 0, 0, 0}};
inline constexpr Dimension force{{1, 1, -2, 0, 0, 0}};
inline constexpr Dimension energy{{2, 1, -2, 0, 0, 0}};
inline constexpr Dimension concentration{{-3, 0, 0, 0, 1, 0}};  // mol/m^3
inline constexpr Dimension voltage{{2, 1, -3, 0, 0, -1}};
}  // namespace dim

struct Quantity {
  double value_si;
  Dimension dimension;
};

// Parses "<number> [unit expression]". Units: products and quotients of symbols with optional
// integer powers ("kg/m^3", "mPa*s", "m^2 s^-1"). Throws std::invalid_argument with a message
// naming the offending part.
Quantity parse_quantity(std::string_view text);

// A readable name for a dimension, with a typical unit ("velocity (m/s)").
std::string describe(const Dimension& d);

}  // namespace cloglb
