#include <filesystem>

#include <catch2/catch.hpp>

#include "haif/core/error.hpp"
#include "haif/core/files.hpp"
#include "haif/core/hash.hpp"
#include "test_support.hpp"

using namespace haif;

TEST_CASE("files: atomic writes replace the file whole and leave no temporary behind", "[core][files]") {
  const std::filesystem::path dir = haif::test::scratch_dir("core_files");
  const std::string path = (dir / "a.txt").string();
  write_file_atomic(path, "first");
  write_file_atomic(path, "second");
  CHECK(read_file(path) == "second");
  CHECK(sha256_file_hex(path) == sha256_hex("second"));
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) entries += entry.is_regular_file();
  CHECK(entries == 1);
  CHECK_THROWS_AS(write_file_atomic((dir / "missing" / "b.txt").string(), "x"), Error);
  CHECK_THROWS_AS(read_file((dir / "nope.txt").string()), FormatError);
  std::filesystem::remove_all(dir);
}
