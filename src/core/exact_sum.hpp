#pragma once
// A sum of doubles that is exact until its one final rounding, so it does not depend on the
// order of its terms: the same bits on any rank count and thread count, which a distributed run
// needs of every sum it reports. The terms accumulate in a fixed-point integer spanning every
// double (Kulisch's long accumulator: U. Kulisch, Computer Arithmetic and Validity, de Gruyter
// 2013), in 32-bit digits held in 64-bit words so that carries wait until the end. About ten
// operations per term: for diagnostics, not for a sweep.
#include <array>
#include <cstdint>

namespace cloglb {

class ExactSum {
 public:
  void add(double x);
  ExactSum& operator+=(const ExactSum& other);
  // The sum rounded to the nearest double (ties to even); infinite or NaN if a term was.
  double value() const;

  // The digits, for moving a sum between ranks (parallel::sum).
  static constexpr int kDigits = 72;  // 32 bits each, from 2^-1152 up to 2^1152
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
