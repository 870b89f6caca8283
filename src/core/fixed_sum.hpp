#pragma once
// A sum of doubles in fixed point: each term truncated to a multiple of 2^-80 and the multiples
// added as integers, so the sum does not depend on the order of its terms (the same bits on any
// rank count and thread count, like ExactSum) at a few operations per term: for sums over every
// cell of a region, every step (the control volumes). What it gives up is the terms' bits below
// 2^-80 (8e-25) each, an absolute resolution far below a double's rounding of any term of size
// 1e-8 or more; terms must stay below 2^23 in magnitude (lattice units: momentum densities and
// their moments about a nearby centre are below 100), and a larger or non-finite one makes the
// sum NaN. Partial sums move between ranks as ExactSums, which hold them exactly.
#include <cmath>
#include <cstdint>
#include <limits>

#include "core/exact_sum.hpp"

namespace cloglb {

class FixedSum {
  // GCC and Clang's 128-bit integers (the extension keyword keeps -Wpedantic quiet)
  __extension__ typedef __int128 Wide;
  __extension__ typedef unsigned __int128 UnsignedWide;

 public:
  void add(double x) {
    if (!(std::abs(x) < kLimit)) {
      invalid_ = true;
      return;
    }
    // x 2^40 = high + rest exactly (truncation towards zero, then the exact remainder); the rest
    // times 2^40, truncated, is the part down to 2^-80
    const double scaled = x * kScale;
    const auto high = static_cast<std::int64_t>(scaled);
    const double rest = scaled - static_cast<double>(high);
    high_ += high;
    low_ += static_cast<std::int64_t>(rest * kScale);
  }
  FixedSum& operator+=(const FixedSum& other) {
    high_ += other.high_;
    low_ += other.low_;
    invalid_ |= other.invalid_;
    return *this;
  }
  // The sum exactly, for adding partial sums over ranks (parallel::Comm's ExactSum reductions).
  ExactSum exact() const {
    ExactSum s;
    if (invalid_) {
      s.add(std::numeric_limits<double>::quiet_NaN());
      return s;
    }
    // high 2^-40 + low 2^-80, each split into 32-bit limbs that doubles hold exactly
    for (const auto& [value, scale] : {std::pair{high_, -40}, std::pair{low_, -80}}) {
      const bool negative = value < 0;
      const UnsignedWide magnitude =
          negative ? -static_cast<UnsignedWide>(value) : static_cast<UnsignedWide>(value);
      for (int limb = 0; limb < 4; ++limb) {
        const auto bits = static_cast<std::uint64_t>((magnitude >> (32 * limb)) & 0xffffffffu);
        const double part = std::ldexp(static_cast<double>(bits), scale + 32 * limb);
        s.add(negative ? -part : part);
      }
    }
    return s;
  }
  double value() const { return exact().value(); }

 private:
  static constexpr double kScale = 1099511627776.0;  // 2^40
  static constexpr double kLimit = 8388608.0;        // 2^23: |x| 2^40 < 2^63
  // the terms' parts (each below 2^63) summed in 128 bits: no overflow before 2^64 terms
  Wide high_ = 0, low_ = 0;
  bool invalid_ = false;
};

}  // namespace cloglb
