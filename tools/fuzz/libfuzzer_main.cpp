// libFuzzer's entry (clang -fsanitize=fuzzer): a defect aborts, so libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "case_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string defect;
  if (cloglb::fuzz::check_untrusted_case(std::string(reinterpret_cast<const char*>(data), size),
                                         defect) == cloglb::fuzz::Outcome::defect) {
    std::fprintf(stderr, "%s\n", defect.c_str());
    std::abort();
  }
  return 0;
}
