#include "haif/core/hash.hpp"

#include <fstream>
#include <vector>

#include <openssl/evp.h>

#include "haif/core/error.hpp"

namespace haif {
namespace {

// One OpenSSL digest (SHA-NI where the CPU has it, several GB/s for the datasets and checkpoints
// SHA-256 fingerprints); SHA-512 seeds the maze RNG.
template <std::size_t kBytes>
class Digest {
 public:
  explicit Digest(const EVP_MD* kind) : context_(EVP_MD_CTX_new()) {
    if (context_ == nullptr || EVP_DigestInit_ex(context_, kind, nullptr) != 1) throw Error("OpenSSL digest init failed");
  }
  ~Digest() { EVP_MD_CTX_free(context_); }
  Digest(const Digest&) = delete;
  Digest& operator=(const Digest&) = delete;
  void update(const void* data, std::size_t size) { EVP_DigestUpdate(context_, data, size); }
  std::array<std::uint8_t, kBytes> finish() {
    std::array<std::uint8_t, kBytes> digest{};
    unsigned int length = 0;
    EVP_DigestFinal_ex(context_, digest.data(), &length);
    return digest;
  }

 private:
  EVP_MD_CTX* context_;
};

}  // namespace

std::array<std::uint8_t, 64> sha512(std::string_view bytes) {
  Digest<64> h(EVP_sha512());
  h.update(bytes.data(), bytes.size());
  return h.finish();
}

std::array<std::uint8_t, 32> sha256(std::string_view bytes) {
  Digest<32> h(EVP_sha256());
  h.update(bytes.data(), bytes.size());
  return h.finish();
}

std::string to_hex(const std::uint8_t* bytes, std::size_t count) {
  static const char* kDigits = "0123456789abcdef";
  std::string out(2 * count, '0');
  for (std::size_t i = 0; i < count; ++i) {
    out[2 * i] = kDigits[bytes[i] >> 4];
    out[2 * i + 1] = kDigits[bytes[i] & 15];
  }
  return out;
}

std::string sha256_hex(std::string_view bytes) {
  const auto digest = sha256(bytes);
  return to_hex(digest.data(), digest.size());
}

std::string sha256_file_hex(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path + ": cannot open file");
  Digest<32> h(EVP_sha256());
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h.update(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  const auto digest = h.finish();
  return to_hex(digest.data(), digest.size());
}

}  // namespace haif
