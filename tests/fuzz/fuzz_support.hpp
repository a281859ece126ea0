#pragma once
// What every fuzz target shares. A reader may reject its input only with a haif::Error (the one
// line a user sees); anything else that escapes -- a JSON library exception, std::out_of_range,
// a bad_alloc from a size read off the input -- is a finding, and so are crashes, hangs, leaks and
// undefined behaviour (AddressSanitizer and UBSan, tools/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "haif/core/error.hpp"

namespace haif::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

template <class Body>
int run_reader(const char* target, Body&& body) {
  try {
    body();
  } catch (const haif::Error&) {
    // the documented rejection
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: an exception other than haif::Error escaped: %s\n", target, e.what());
    std::abort();
  }
  return 0;
}

}  // namespace haif::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
