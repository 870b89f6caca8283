#include "io/case_reader.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <sstream>

#include "core/error.hpp"

namespace cloglb::io {

namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string parent_of(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

// Levenshtein distance, for "did you mean" hints on misspelt keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t prev = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cur = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] != b[j - 1])});
      prev = cur;
    }
  }
  return d[b.size()];
}

std::string last_part(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::str() const {
  const bool no_lo = lo <= -1e308, no_hi = hi >= 1e308;
  if (no_lo && no_hi) return "any finite number";
  if (no_hi) return std::string(lo_open ? "> " : ">= ") + fmt(lo);
  if (no_lo) return std::string(hi_open ? "< " : "<= ") + fmt(hi);
  return std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + (hi_open ? ")" : "]");
}

CaseReader::CaseReader(const std::string& text, const std::string& file) : file_(file) {
  try {
    root_ = toml::parse(std::string_view(text), std::string_view(file));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw CaseError(file + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                    ": TOML syntax error: " + std::string(e.description()));
  }
}

void CaseReader::apply_overrides(const std::vector<std::string>& assignments) {
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw CaseError("--set " + a + ": expected key=value, e.g. --set lbm.tau=0.8");
    const std::string path = a.substr(0, eq), value = a.substr(eq + 1);
    toml::table snippet;
    try {
      snippet = toml::parse(std::string_view("v = " + value), std::string_view("--set"));
    } catch (const toml::parse_error&) {
      snippet = toml::table{{"v", value}};  // a bare word: take it as a string
    }
    toml::table* t = &root_;
    std::string rest = path;
    for (auto dot = rest.find('.'); dot != std::string::npos; dot = rest.find('.')) {
      const std::string part = rest.substr(0, dot);
      rest = rest.substr(dot + 1);
      if (part.find_first_of("[]\"'") != std::string::npos)
        throw CaseError("--set " + a + ": '" + part +
                        "' is not a section name; valid: section.key=value or "
                        "section.key[i]=value (an element of an array)");
      if (!t->contains(part)) t->insert_or_assign(part, toml::table{});
      t = (*t)[part].as_table();
      if (!t) throw CaseError("--set " + a + ": '" + part + "' is not a section");
    }
    // key[i][j]...: an element of an array the case file holds
    const auto bracket = rest.find('[');
    const std::string key = rest.substr(0, bracket);
    if (key.empty() || key.find_first_of("]\"'") != std::string::npos)
      throw CaseError("--set " + a + ": '" + rest + "' is not a key; valid: key=value or key[i]=value");
    if (bracket == std::string::npos) {
      snippet["v"].node()->visit([&](auto& n) { t->insert_or_assign(key, n); });
    } else {
      const std::string array_path = path.substr(0, path.size() - (rest.size() - bracket));
      toml::node* node = t->get(key);
      std::string at = array_path;
      std::size_t pos = bracket;
      toml::array* arr = nullptr;
      std::size_t index = 0;
      while (pos < rest.size()) {
        const auto close = rest.find(']', pos);
        const std::string digits =
            close == std::string::npos ? "" : rest.substr(pos + 1, close - pos - 1);
        if (digits.empty() || digits.size() > 9 ||
            digits.find_first_not_of("0123456789") != std::string::npos)
          throw CaseError("--set " + a + ": '" + rest.substr(pos) +
                          "' is not an index; valid: [0], [1], ...");
        arr = node ? node->as_array() : nullptr;
        if (!arr)
          throw CaseError("--set " + a + ": " + at +
                          " is not an array in the case file; set the whole array instead (" +
                          at + "=[...])");
        index = std::size_t(std::stoul(digits));
        if (index >= arr->size())
          throw CaseError("--set " + a + ": " + at + " has " + std::to_string(arr->size()) +
                          " elements; valid indices 0 to " +
                          std::to_string(arr->size() ? arr->size() - 1 : 0));
        at += "[" + digits + "]";
        node = arr->get(index);
        pos = close + 1;
      }
      snippet["v"].node()->visit([&](auto& n) { arr->replace(arr->cbegin() + long(index), n); });
    }
    overridden_[path] = "--set " + a;
  }
}

namespace {
// The key a path names, without array indices: particles.positions[3] -> particles.positions.
std::string without_indices(const std::string& path) {
  return path.substr(0, path.find('['));
}
}  // namespace

const toml::node* CaseReader::find(const std::string& path) const {
  return root_.at_path(path).node();
}

const toml::node* CaseReader::lookup(const std::string& path) {
  known_.insert(without_indices(path));
  return find(path);
}

bool CaseReader::has(const std::string& path) const { return find(path) != nullptr; }

std::string CaseReader::misspelling_of(const std::string& path) const {
  const std::string section = parent_of(path), name = last_part(path);
  const toml::node* parent = section.empty() ? &root_ : find(section);
  if (!parent || !parent->is_table()) return "";
  for (auto&& [key, node] : *parent->as_table()) {
    const std::string k(key.str());
    (void)node;
    if (k != name && edit_distance(k, name) <= 2) return section.empty() ? k : section + "." + k;
  }
  return "";
}

std::string CaseReader::where(const std::string& path) const {
  if (auto it = overridden_.find(path); it != overridden_.end()) return it->second;
  const toml::node* n = find(path);
  if (!n) return file_;
  const auto& b = n->source().begin;
  return file_ + ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
}

void CaseReader::fail(const std::string& path, const std::string& what,
                      const std::string& valid) const {
  std::string m = where(path) + ": key '" + path + "': " + what;
  if (what == "missing required key") {
    const std::string near = misspelling_of(path);
    if (!near.empty()) m += " (found '" + near + "': a misspelling?)";
  }
  if (!valid.empty()) m += ". Valid: " + valid;
  throw CaseError(m);
}

double CaseReader::to_quantity(const toml::node& n, const std::string& path, const Dimension& d,
                               Range r) {
  double v = 0;
  if (n.is_number()) {
    v = *n.value<double>();
  } else if (n.is_string()) {
    Quantity q{};
    try {
      q = parse_quantity(n.as_string()->get());
    } catch (const std::invalid_argument& e) {
      fail(path, e.what(),
           describe(d) + ", e.g. a number in SI units or a string such as \"4.5 mm/s\"");
    }
    if (!(q.dimension == d))
      fail(path, "wrong units: \"" + n.as_string()->get() + "\" is " + describe(q.dimension),
           describe(d));
    v = q.value_si;
  } else {
    fail(path, "expected " + describe(d) + ", got " + type_name(n),
         "a number (SI) or a string with units");
  }
  if (!r.contains(v))
    fail(path, "value " + fmt(v) + " (SI) is out of range", r.str() + " in SI units");
  return v;
}

double CaseReader::quantity(const std::string& path, const Dimension& d, Range r,
                            std::optional<double> fallback) {
  const toml::node* n = lookup(path);
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", describe(d));
  }
  return to_quantity(*n, path, d, r);
}

std::array<double, 3> CaseReader::quantity3(const std::string& path, const Dimension& d, Range r,
                                            std::optional<std::array<double, 3>> fallback) {
  const toml::node* n = lookup(path);
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", "an array of three components, each " + describe(d));
  }
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3)
    fail(path,
         "expected an array of three components, got " + type_name(*n) +
             (a ? " of " + std::to_string(a->size()) : ""),
         "[x, y, z], each " + describe(d));
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = to_quantity(*a->get(i), path, d, r);
  return out;
}

double CaseReader::number(const std::string& path, Range r, std::optional<double> fallback) {
  return quantity(path, dim::none, r, fallback);
}

std::int64_t CaseReader::integer(const std::string& path, std::int64_t lo, std::int64_t hi,
                                 std::optional<std::int64_t> fallback) {
  const toml::node* n = lookup(path);
  const std::string valid =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", valid);
  }
  if (!n->is_integer()) fail(path, "expected an integer, got " + type_name(*n), valid);
  const std::int64_t v = *n->value<std::int64_t>();
  if (v < lo || v > hi) fail(path, "value " + std::to_string(v) + " is out of range", valid);
  return v;
}

std::array<int, 3> CaseReader::integer3(const std::string& path, int lo, int hi) {
  const toml::node* n = lookup(path);
  const std::string valid =
      "[nx, ny, nz], integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!n) fail(path, "missing required key", valid);
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3)
    fail(path, "expected an array of three integers, got " + type_name(*n), valid);
  std::array<int, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_integer())
      fail(path, "component " + std::to_string(i) + " is " + type_name(e), valid);
    const std::int64_t v = *e.value<std::int64_t>();
    if (v < lo || v > hi)
      fail(path, "component " + std::to_string(i) + " = " + std::to_string(v) + " is out of range",
           valid);
    out[i] = int(v);
  }
  return out;
}

bool CaseReader::boolean(const std::string& path, std::optional<bool> fallback) {
  const toml::node* n = lookup(path);
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", "true or false");
  }
  if (!n->is_boolean()) fail(path, "expected a boolean, got " + type_name(*n), "true or false");
  return *n->value<bool>();
}

std::string CaseReader::text(const std::string& path, std::optional<std::string> fallback) {
  const toml::node* n = lookup(path);
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", "a string");
  }
  if (!n->is_string()) fail(path, "expected a string, got " + type_name(*n), "a string");
  return n->as_string()->get();
}

std::string CaseReader::choice(const std::string& path, const std::vector<std::string>& choices,
                               std::optional<std::string> fallback) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  const toml::node* n = lookup(path);
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", "one of " + list);
  }
  if (!n->is_string()) fail(path, "expected a string, got " + type_name(*n), "one of " + list);
  const std::string v = n->as_string()->get();
  for (const auto& c : choices)
    if (v == c) return v;
  fail(path, "\"" + v + "\" is not an option", "one of " + list);
}

int CaseReader::array_size(const std::string& path) {
  const toml::node* n = lookup(path);
  if (!n) return 0;
  if (!n->is_array()) fail(path, "expected an array, got " + type_name(*n), "an array");
  return int(n->as_array()->size());
}

std::vector<std::string> CaseReader::choice_list(const std::string& path,
                                                 const std::vector<std::string>& choices,
                                                 std::optional<std::vector<std::string>> fallback) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  const std::string valid = "an array of distinct entries from " + list;
  const toml::node* n = lookup(path);
  if (!n) {
    if (fallback) return *fallback;
    fail(path, "missing required key", valid);
  }
  const toml::array* a = n->as_array();
  if (!a) fail(path, "expected an array, got " + type_name(*n), valid);
  std::vector<std::string> out;
  for (const auto& e : *a) {
    if (!e.is_string()) fail(path, "an entry is " + type_name(e), valid);
    const std::string v = e.as_string()->get();
    if (std::find(choices.begin(), choices.end(), v) == choices.end())
      fail(path, "\"" + v + "\" is not an option", valid);
    if (std::find(out.begin(), out.end(), v) != out.end())
      fail(path, "\"" + v + "\" is listed twice", valid);
    out.push_back(v);
  }
  return out;
}

void CaseReader::require_section(const std::string& section, const std::string& what_it_holds) {
  const toml::node* n = find(section);
  if (!n) {
    const std::string near = misspelling_of(section);
    throw CaseError(file_ + ": missing section [" + section + "] (" + what_it_holds + ")" +
                    (near.empty() ? "" : "; found [" + near + "]: a misspelling?"));
  }
  if (!n->is_table())
    fail(section, "expected a section (table), got " + type_name(*n),
         "[" + section + "] with " + what_it_holds);
}

void CaseReader::finish() const {
  // valid keys grouped by their section, for the message
  auto valid_in = [&](const std::string& section) {
    std::string list;
    for (const auto& k : known_)
      if (parent_of(k) == section)
        list += (list.empty() ? "" : ", ") + k.substr(section.empty() ? 0 : section.size() + 1);
    return list;
  };
  auto section_known = [&](const std::string& s) {
    for (const auto& k : known_)
      if (k.rfind(s + ".", 0) == 0) return true;
    return false;
  };
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& t, const std::string& prefix) {
        for (auto&& [key, node] : t) {
          const std::string name(key.str());
          const std::string path = prefix.empty() ? name : prefix + "." + name;
          // a quoted key such as "lbm.magic" = 5 is one key with a dot in its name, which no
          // section holds: decided on the literal name, never matched to the path lbm.magic
          if (name.empty() || name.find_first_of(".[]") != std::string::npos) {
            const auto& b = node.source().begin;
            throw CaseError(file_ + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                            ": key \"" + name + "\"" +
                            (prefix.empty() ? std::string() : " in [" + prefix + "]") +
                            ": a quoted key with '.', '[' or ']' in its name, which no section "
                            "holds. Valid: dotted keys unquoted (lbm.magic = 5) or [lbm] magic = 5");
          }
          if (node.is_table() && !known_.count(path)) {
            if (!section_known(path)) {
              std::string sections;
              std::set<std::string> seen;
              for (const auto& k : known_) {
                const std::string p = parent_of(k);
                if (parent_of(p) == prefix && !p.empty() && seen.insert(p).second)
                  sections += (sections.empty() ? "" : ", ") + ("[" + p + "]");
              }
              fail(path, "unknown section", sections.empty() ? "no sub-sections here" : sections);
            }
            walk(*node.as_table(), path);
          } else if (!known_.count(path)) {
            const std::string v = valid_in(prefix);
            std::string hint;
            for (const auto& k : known_)
              if (parent_of(k) == prefix &&
                  edit_distance(last_part(k), std::string(key.str())) <= 2)
                hint = " (did you mean '" + last_part(k) + "'?)";
            fail(path, "unknown key" + hint,
                 v.empty() ? "no keys here" : "keys in [" + prefix + "]: " + v);
          }
        }
      };
  walk(root_, "");
}

}  // namespace cloglb::io
