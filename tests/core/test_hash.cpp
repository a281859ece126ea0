#include <catch2/catch.hpp>

#include "haif/core/hash.hpp"

using namespace haif;

TEST_CASE("hash: SHA-512 and SHA-256 match the FIPS 180 test vectors", "[core][hash]") {
  const auto digest = sha512("abc");
  CHECK(to_hex(digest.data(), digest.size()) ==
        "ddaf35a193617abacc417349ae20413112e6fa4e89a97ea20a9eeee64b55d39a2192992a274fc1a836ba3c23a3feebbd454d4423643ce80e2a9ac94fa54ca49f");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  // Two blocks: the 448-bit message of FIPS 180-2.
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}
