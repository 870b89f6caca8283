#pragma once
// One table of names per enum: the case reader's choices, to_string and the "Valid: ..." lists
// all read it, so a value and its name have one home. A table lives beside its enum:
//   inline constexpr Named<Colour> kColourNames[] = {{Colour::red, "red"}, ...};
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cloglb {

template <class E>
struct Named {
  E value;
  const char* name;
};

// The name of v ("?" for a value the table lacks, which is a bug of the table).
template <class E, std::size_t N>
constexpr const char* name_of(const Named<E> (&table)[N], E v) {
  for (const auto& e : table)
    if (e.value == v) return e.name;
  return "?";
}

template <class E, std::size_t N>
std::optional<E> value_of(const Named<E> (&table)[N], std::string_view name) {
  for (const auto& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

template <class E, std::size_t N>
std::vector<std::string> names_of(const Named<E> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& e : table) out.emplace_back(e.name);
  return out;
}

}  // namespace cloglb
