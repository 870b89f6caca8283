// The fuzzer's short form, built with any compiler and run by ctest: mutants of a corpus of case
// files (the cases and the bad cases), made by a fixed-seed generator so that a failure repeats,
// each checked like libFuzzer's entry. Mutations: a byte flipped, deleted or inserted, a line
// removed or repeated, a line of another file spliced in, a number replaced by an extreme one.
//   mutation_driver [--inputs N] [--seed S] [--save DIR] CORPUS_DIR...
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "case_entry.hpp"

namespace {

std::vector<std::string> lines_of(const std::string& t) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= t.size(); ++i)
    if (i == t.size() || t[i] == '\n') {
      out.push_back(t.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string t;
  for (const auto& l : lines) t += l + "\n";
  return t;
}

const char* kExtremes[] = {"0",     "-0",     "-1",      "1e300",  "-1e300", "1e-300", "nan",
                           "inf",   "-inf",   "1e20",    "4294967296", "9223372036854775807",
                           "\"1e300 s\"", "\"-5 um\"", "\"0 m\"", "[]",   "[0,0,0]",
                           "[1e9,1e9,1e9]", "\"\"",   "true",   "\"nan m/s\""};

std::string mutate(const std::vector<std::string>& corpus, std::mt19937_64& rng) {
  auto pick = [&](std::size_t n) { return std::size_t(rng() % (n ? n : 1)); };
  std::string t = corpus[pick(corpus.size())];
  const int rounds = 1 + int(pick(3));
  for (int r = 0; r < rounds; ++r) {
    auto lines = lines_of(t);
    switch (pick(7)) {
      case 0:
        if (!t.empty()) t[pick(t.size())] ^= char(1 << pick(8));
        break;
      case 1:
        if (!t.empty()) t.erase(pick(t.size()), 1 + pick(8));
        break;
      case 2:
        t.insert(pick(t.size() + 1), 1, char(pick(256)));
        break;
      case 3:
        if (!lines.empty()) lines.erase(lines.begin() + long(pick(lines.size())));
        t = joined(lines);
        break;
      case 4:
        if (!lines.empty()) lines.insert(lines.begin() + long(pick(lines.size())), lines[pick(lines.size())]);
        t = joined(lines);
        break;
      case 5: {
        const auto other = lines_of(corpus[pick(corpus.size())]);
        if (!other.empty()) lines.insert(lines.begin() + long(pick(lines.size() + 1)), other[pick(other.size())]);
        t = joined(lines);
        break;
      }
      default: {  // the value of a `key = value` line replaced by an extreme one
        if (lines.empty()) break;
        auto& l = lines[pick(lines.size())];
        const auto eq = l.find('=');
        if (eq != std::string::npos)
          l = l.substr(0, eq + 1) + " " + kExtremes[pick(std::size(kExtremes))];
        t = joined(lines);
      }
    }
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  long inputs = 2000;
  std::uint64_t seed = 1;
  std::string save;
  std::vector<std::string> corpus;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--inputs" && i + 1 < argc) {
      inputs = std::atol(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--save" && i + 1 < argc) {
      save = argv[++i];
    } else {
      for (const auto& e : std::filesystem::recursive_directory_iterator(a))
        if (e.path().extension() == ".toml") {
          std::ifstream in(e.path(), std::ios::binary);
          corpus.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
    }
  }
  if (corpus.empty()) {
    std::fprintf(stderr, "usage: mutation_driver [--inputs N] [--seed S] [--save DIR] CORPUS_DIR...\n");
    return 2;
  }
  std::mt19937_64 rng(seed);
  int defects = 0;
  long accepted = 0;
  for (long n = 0; n < inputs; ++n) {
    const std::string text = mutate(corpus, rng);
    std::string defect;
    const auto outcome = cloglb::fuzz::check_untrusted_case(text, defect);
    accepted += outcome == cloglb::fuzz::Outcome::accepted;
    if (outcome == cloglb::fuzz::Outcome::defect) {
      ++defects;
      std::printf("input %ld: %s\n", n, defect.c_str());
      if (!save.empty()) {
        std::filesystem::create_directories(save);
        std::ofstream(std::filesystem::path(save) / ("defect-" + std::to_string(n) + ".toml")) << text;
      }
    }
  }
  std::printf("%ld mutants of %zu case files (seed %llu): %ld accepted by check, %ld refused "
              "with a message, %d defects\n",
              inputs, corpus.size(), (unsigned long long)seed, accepted, inputs - accepted - defects,
              defects);
  return defects ? 1 : 0;
}
