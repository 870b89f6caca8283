#include "core/exact_sum.hpp"

#include <cmath>
#include <cstring>

namespace cloglb {

namespace {

constexpr int kBias = ExactSum::kBias;
// GCC and Clang's 128-bit integer (the extension keyword keeps -Wpedantic quiet).
__extension__ typedef unsigned __int128 Wide;

}  // namespace

// Each digit back into [0, 2^32) but the top one, which keeps the sign.
void ExactSum::carry() {
  for (int d = 0; d + 1 < kDigits; ++d) {
    const std::int64_t c = digits_[d] >> 32;  // floor division by 2^32
    digits_[d] -= c * (std::int64_t(1) << 32);
    digits_[d + 1] += c;
  }
  pending_ = 0;
}

ExactSum& ExactSum::operator+=(const ExactSum& other) {
  ExactSum o = other;
  o.carry();
  carry();
  for (int d = 0; d < kDigits; ++d) digits_[d] += o.digits_[d];
  special_ += o.special_;
  carry();
  return *this;
}

ExactSum ExactSum::from(const std::array<std::int64_t, kDigits>& digits, double special) {
  ExactSum s;
  s.digits_ = digits;
  s.special_ = special;
  s.carry();
  return s;
}

double ExactSum::value() const {
  if (special_ != 0 || std::isnan(special_)) return special_;
  ExactSum s = *this;
  s.carry();
  std::array<std::int64_t, kDigits> d = s.digits_;
  const bool negative = d[kDigits - 1] < 0;
  if (negative) {  // the magnitude: two's complement over the digits
    std::int64_t borrow = 0;
    for (int i = 0; i < kDigits; ++i) {
      std::int64_t v = -d[i] - borrow;
      borrow = 0;
      if (v < 0 && i + 1 < kDigits) v += std::int64_t(1) << 32, borrow = 1;
      d[i] = v;
    }
  }
  int top = kDigits - 1;
  while (top >= 0 && d[top] == 0) --top;
  if (top < 0) return 0.0;
  // the top three digits (at least 65 significant bits) and a sticky bit for the rest, so the
  // one conversion to double rounds as the exact sum would
  Wide v = 0;
  for (int i = top; i > top - 3; --i)
    v = (v << 32) | static_cast<Wide>(i >= 0 ? std::uint64_t(d[i]) : 0u);
  bool sticky = false;
  for (int i = top - 3; i >= 0; --i) sticky = sticky || d[i] != 0;
  if (sticky) v |= 1;
  const double r = std::ldexp(static_cast<double>(v), 32 * (top - 2 - kBias));
  return negative ? -r : r;
}

}  // namespace cloglb
