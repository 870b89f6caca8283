#pragma once
// Strict, schema-by-use reader of TOML case files. Every value is read through a typed accessor
// that states its dimension and valid range; finish() then rejects every key that no accessor
// asked for, listing the valid ones. Errors name file:line:column, the key, what is wrong and what
// would be valid (DEVELOPERS.md, "Bad input").
#include <toml++/toml.h>

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/names.hpp"
#include "core/quantity.hpp"

namespace cloglb::io {

// A closed or open interval for range checks, printed in error messages.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  static Range positive() { return {0, 1e308, true, false}; }
  static Range non_negative() { return {0, 1e308, false, false}; }
  static Range any() { return {}; }
  bool contains(double v) const;
  std::string str() const;
};

class CaseReader {
 public:
  // Parses `text` (named `file` in messages). Throws CaseError on a TOML syntax error.
  CaseReader(const std::string& text, const std::string& file);

  // Applies `--set key=value` overrides before anything is read.
  void apply_overrides(const std::vector<std::string>& assignments);

  bool has(const std::string& path) const;
  // A physical quantity: a bare number is SI, a string carries units ("4.5 mm/s").
  double quantity(const std::string& path, const Dimension& d, Range r,
                  std::optional<double> fallback = std::nullopt);
  std::array<double, 3> quantity3(const std::string& path, const Dimension& d, Range r,
                                  std::optional<std::array<double, 3>> fallback = std::nullopt);
  double number(const std::string& path, Range r, std::optional<double> fallback = std::nullopt);
  std::int64_t integer(const std::string& path, std::int64_t lo, std::int64_t hi,
                       std::optional<std::int64_t> fallback = std::nullopt);
  std::array<int, 3> integer3(const std::string& path, int lo, int hi);
  bool boolean(const std::string& path, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& path, std::optional<std::string> fallback = std::nullopt);
  // One of `choices`; the error lists them.
  std::string choice(const std::string& path, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt);
  // One of an enum's names (core/names.hpp), as its value.
  template <class E, std::size_t N>
  E choice(const std::string& path, const Named<E> (&table)[N],
           std::optional<E> fallback = std::nullopt) {
    std::optional<std::string> f;
    if (fallback) f = name_of(table, *fallback);
    return *value_of(table, choice(path, names_of(table), f));
  }

  // Number of entries of an array (0 when absent); entries are read as "path[i]".
  int array_size(const std::string& path);

  // A list of distinct entries from `choices`.
  std::vector<std::string> choice_list(
      const std::string& path, const std::vector<std::string>& choices,
      std::optional<std::vector<std::string>> fallback = std::nullopt);

  // Declares a section as required (error names it and its keys if missing).
  void require_section(const std::string& section, const std::string& what_it_holds);
  // Rejects keys and sections that no accessor asked for.
  void finish() const;

  // An error at `path` (its location if present): "file:line:col: key 'path': what. Valid: valid."
  [[noreturn]] void fail(const std::string& path, const std::string& what,
                         const std::string& valid) const;
  const std::string& file() const { return file_; }

 private:
  const toml::node* find(const std::string& path) const;
  const toml::node* lookup(const std::string& path);  // marks the key as known
  std::string where(const std::string& path) const;
  // A key beside `path` spelt within two edits of it, or "".
  std::string misspelling_of(const std::string& path) const;
  double to_quantity(const toml::node& n, const std::string& path, const Dimension& d, Range r);

  std::string file_;
  toml::table root_;
  std::set<std::string> known_;
  std::map<std::string, std::string> overridden_;  // path -> the --set text that gave it
};

}  // namespace cloglb::io
