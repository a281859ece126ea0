#pragma once
// Seeds are checked as text before CLI11 converts them: CLI11 2.1 turns an unsigned number too
// large for 64 bits into the largest one without a word, so that
// `--seed 99999999999999999999` would run seed 18446744073709551615 instead of being refused.
#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

#include <CLI/CLI.hpp>

namespace haif::tools {

// "" for a decimal number of 0..2^64-1, else what is wrong with it.
inline std::string seed_text_error(const std::string& text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    return "expected a whole number 0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got '" + text + "'";
  }
  return "";
}

inline const CLI::Validator kSeedNumber([](std::string& text) { return seed_text_error(text); }, "SEED");

}  // namespace haif::tools
