#pragma once
// The checksum of a checkpoint: a sum, modulo 2^64, of one mixed word per stored element, the word
// a bijection of the element's bits for its field and index (the SplitMix64 finaliser, Steele,
// Lea & Flood 2014, "Fast splittable pseudorandom number generators", OOPSLA). Any change of one
// element therefore changes the sum; several changes cancel with probability 2^-64. Because the
// sum does not depend on the order of its terms, each rank of a distributed run can add its part
// of a field (at the field's global indices) and the parts be added in any order: the checksum
// survives collective writes and a restart on another rank count.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace cloglb::io {

inline std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class Checksum {
 public:
  std::uint64_t value() const { return sum_; }

  // Elements first .. first + n of the field `name` (a part of it, at its global indices). A
  // field's length is not in its sum: add it as a field of its own where it matters.
  template <class T>
  void add(const std::string& name, const T* values, std::size_t n, std::size_t first = 0) {
    static_assert(sizeof(T) <= 8, "one word per element");
    const std::uint64_t field = field_key(name);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &values[i], sizeof(T));
      sum_ += mix64(mix64(field + (first + i)) ^ bits);
    }
  }
  template <class T>
  void add(const std::string& name, const std::vector<T>& v) {
    add(name, v.data(), v.size());
  }
  void add(const std::string& name, const std::string& text) { add(name, text.data(), text.size()); }

 private:
  // the field's name as a key, so that equal values in different fields give different words
  static std::uint64_t field_key(const std::string& name) {
    std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
    for (unsigned char ch : name) h = (h ^ ch) * 0x100000001b3ULL;
    return mix64(h);
  }
  std::uint64_t sum_ = 0;
};

}  // namespace cloglb::io
