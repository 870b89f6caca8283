#pragma once
// A sum of doubles that is exact until its one final rounding, so it does not depend on the
// order of its terms: the same bits on any rank count and thread count, which a distributed run
// needs of every sum it reports. The terms accumulate in a fixed-point integer spanning every
// double (Kulisch's long accumulator: U. Kulisch, Computer Arithmetic and Validity, de Gruyter
// 2013), in 32-bit digits held in 64-bit words so that carries wait until the end. About ten
// operations per term: for diagnostics, not for a sweep.
#include <array>
#include <cstdint>
#include <cstring>

namespace cloglb {

class ExactSum {
 public:
  // Inline: the control volumes add several terms for every cell of every sphere, every step.
  void add(double x) {
    // x = mant 2^(e - 1075) from its bits (no frexp)
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int e = int((bits >> 52) & 0x7ff);
    std::uint64_t mant = bits & ((std::uint64_t(1) << 52) - 1);
    if (e == 0x7ff) {  // infinite or NaN
      special_ += x;
      return;
    }
    if (e == 0) {
      if (mant == 0) return;
    } else {
      mant |= std::uint64_t(1) << 52;
    }
    const int bit = (e == 0 ? 1 : e) - 1075 + 32 * kBias;  // position of mant's lowest bit
    const int d = bit / 32, shift = bit % 32;
    const bool negative = bits >> 63;
    // mant < 2^53 shifted by < 32: the three 32-bit parts of an 85-bit value
    const std::uint64_t low = mant << shift;  // its bits 0..63 (the top ones wrap off)
    const std::uint64_t high = shift == 0 ? 0 : mant >> (64 - shift);  // its bits 64..84
    const std::int64_t parts[3] = {std::int64_t(low & 0xffffffffu), std::int64_t(low >> 32),
                                   std::int64_t(high)};
    for (int i = 0; i < 3; ++i) digits_[d + i] += negative ? -parts[i] : parts[i];
    if (++pending_ == (std::int64_t(1) << 30)) carry();
  }
  ExactSum& operator+=(const ExactSum& other);
  // The sum rounded to the nearest double (ties to even); infinite or NaN if a term was.
  double value() const;

  // The digits, for moving a sum between ranks (parallel::sum).
  static constexpr int kDigits = 72;  // 32 bits each, from 2^-1152 up to 2^1152
  // Digit d weighs 2^(32 (d - kBias)): 32 kBias must exceed 1074, the lowest bit of a subnormal
  // double being 2^-1074, and the top digits must hold 2^1024 with room for the carries.
  static constexpr int kBias = 36;
  const std::array<std::int64_t, kDigits>& digits() const { return digits_; }
  double special() const { return special_; }
  static ExactSum from(const std::array<std::int64_t, kDigits>& digits, double special);

 private:
  void carry();
  std::array<std::int64_t, kDigits> digits_{};
  std::int64_t pending_ = 0;  // terms since the last carry (a word holds 2^31 of them)
  double special_ = 0;        // the sum of the non-finite terms (0 if none)
};

}  // namespace cloglb
