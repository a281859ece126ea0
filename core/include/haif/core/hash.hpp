#pragma once
// SHA-2 digests: SHA-512 seeds the reference-compatible maze RNG; SHA-256 fingerprints datasets,
// checkpoints and model cards.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace haif {

std::array<std::uint8_t, 64> sha512(std::string_view bytes);
std::array<std::uint8_t, 32> sha256(std::string_view bytes);

std::string to_hex(const std::uint8_t* bytes, std::size_t count);
std::string sha256_hex(std::string_view bytes);
// Streams the file; throws FormatError when it cannot be read.
std::string sha256_file_hex(const std::string& path);

}  // namespace haif
