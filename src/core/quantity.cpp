#include "core/quantity.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace cloglb {

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension r;
  for (int i = 0; i < 6; ++i) r.e[i] = e[i] + o.e[i];
  return r;
}

Dimension Dimension::pow(int n) const {
  Dimension r;
  for (int i = 0; i < 6; ++i) r.e[i] = e[i] * n;
  return r;
}

std::string Dimension::str() const {
  static const char* base[6] = {"m", "kg", "s", "K", "mol", "A"};
  std::string out;
  for (int i = 0; i < 6; ++i) {
    if (e[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += base[i];
    if (e[i] != 1) {
      out += '^';  // two appends: "^" + to_string trips GCC 12's false -Wrestrict (PR 105329)
      out += std::to_string(e[i]);
    }
  }
  return out.empty() ? "1" : out;
}

namespace {

struct UnitSymbol {
  const char* symbol;
  double factor;
  Dimension dim;
};

// Whole-symbol table: prefixed forms are listed explicitly, so "m" is always metre and "mm"
// always millimetre; there is no prefix guessing.
const std::vector<UnitSymbol>& unit_table() {
  using namespace dim;
  static const Dimension volume = length.pow(3);
  static const Dimension energy_d = energy;
  static const Dimension charge{{0, 0, 1, 0, 0, 1}};
  static const std::vector<UnitSymbol> table = {
      {"m", 1.0, length},
      {"cm", 1e-2, length},
      {"mm", 1e-3, length},
      {"um", 1e-6, length},
      {"µm", 1e-6, length},
      {"nm", 1e-9, length},
      {"s", 1.0, time},
      {"ms", 1e-3, time},
      {"us", 1e-6, time},
      {"µs", 1e-6, time},
      {"ns", 1e-9, time},
      {"kg", 1.0, mass},
      {"g", 1e-3, mass},
      {"mg", 1e-6, mass},
      {"K", 1.0, temperature},
      {"mol", 1.0, dim::concentration * length.pow(3)},
      {"mmol", 1e-3, dim::concentration * length.pow(3)},
      {"L", 1e-3, volume},
      {"mL", 1e-6, volume},
      {"M", 1e3, concentration},
      {"mM", 1.0, concentration},
      {"N", 1.0, force},
      {"Pa", 1.0, pressure},
      {"kPa", 1e3, pressure},
      {"mPa", 1e-3, pressure},
      {"J", 1.0, energy_d},
      {"W", 1.0, energy_d * time.pow(-1)},
      {"A", 1.0, Dimension{{0, 0, 0, 0, 0, 1}}},
      {"C", 1.0, charge},
      {"V", 1.0, voltage},
      {"mV", 1e-3, voltage},
  };
  return table;
}

const UnitSymbol* find_unit(std::string_view s) {
  for (const auto& u : unit_table())
    if (s == u.symbol) return &u;
  return nullptr;
}

bool is_symbol_char(unsigned char c) { return std::isalpha(c) || c >= 0x80; }

}  // namespace

Quantity parse_quantity(std::string_view text) {
  std::size_t i = 0;
  auto skip_space = [&] {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  };
  skip_space();
  double value = 0;
  const char* begin = text.data() + i;
  const auto [ptr, ec] = std::from_chars(begin, text.data() + text.size(), value);
  if (ec != std::errc() || ptr == begin)
    throw std::invalid_argument("'" + std::string(text) + "' does not start with a number");
  if (!std::isfinite(value))
    throw std::invalid_argument("'" + std::string(text) + "' is not finite");
  i = static_cast<std::size_t>(ptr - text.data());

  double factor = 1.0;
  Dimension dimension;
  int sign = +1;  // +1 after '*' or a space, -1 right after '/'
  bool first = true;
  for (;;) {
    skip_space();
    if (i >= text.size()) break;
    if (text[i] == '*' || text[i] == '/') {
      if (first)
        throw std::invalid_argument("'" + std::string(text) +
                                    "': unit expression starts with an operator");
      sign = text[i] == '/' ? -1 : +1;
      ++i;
      skip_space();
    } else if (!first) {
      sign = +1;
    }
    const std::size_t start = i;
    while (i < text.size() && is_symbol_char(static_cast<unsigned char>(text[i]))) ++i;
    const std::string_view symbol = text.substr(start, i - start);
    if (symbol.empty())
      throw std::invalid_argument("'" + std::string(text) + "': expected a unit symbol at '" +
                                  std::string(text.substr(start)) + "'");
    const UnitSymbol* u = find_unit(symbol);
    if (!u)
      throw std::invalid_argument(
          "unknown unit '" + std::string(symbol) +
          "' (known: m cm mm um nm s ms us ns kg g mg K mol mmol L mL M mM N "
          "Pa kPa mPa J W A C V mV, combined with * / ^)");
    int power = 1;
    if (i < text.size() && text[i] == '^') {
      ++i;
      int p = 0;
      const auto [pend, pec] = std::from_chars(text.data() + i, text.data() + text.size(), p);
      if (pec != std::errc())
        throw std::invalid_argument("'" + std::string(text) +
                                    "': '^' must be followed by an integer");
      power = p;
      i = static_cast<std::size_t>(pend - text.data());
    }
    power *= sign;
    factor *= std::pow(u->factor, power);
    dimension = dimension * u->dim.pow(power);
    first = false;
  }
  return {value * factor, dimension};
}

std::string describe(const Dimension& d) {
  struct Named {
    Dimension d;
    const char* name;
  };
  static const Named names[] = {
      {dim::none, "a dimensionless number"},
      {dim::length, "a length (m)"},
      {dim::time, "a time (s)"},
      {dim::mass, "a mass (kg)"},
      {dim::temperature, "a temperature (K)"},
      {dim::velocity, "a velocity (m/s)"},
      {dim::density, "a density (kg/m^3)"},
      {dim::kinematic_viscosity, "a kinematic viscosity (m^2/s)"},
      {dim::dynamic_viscosity, "a dynamic viscosity (Pa*s)"},
      {dim::pressure, "a pressure (Pa)"},
      {dim::force_density, "a force density (N/m^3 = Pa/m)"},
      {dim::acceleration, "an acceleration (m/s^2)"},
      {dim::force, "a force (N)"},
      {dim::energy, "an energy (J)"},
      {dim::concentration, "a concentration (mol/m^3; 0.1 M = 100 mol/m^3)"},
      {dim::voltage, "a voltage (V)"},
  };
  for (const auto& n : names)
    if (n.d == d) return n.name;
  return "a quantity in " + d.str();
}

}  // namespace cloglb
