// gzip files (grader/evaluation/data/gzip_file.h), as the student kit ships its large expected outputs:
// a copy inflates back to the same bytes, and every kind of bad file is an error naming it, with
// at most the bound held: more than the bound (a decompression bomb), not gzip, corrupt, truncated,
// data after the stream, missing.
#include <catch2/catch.hpp>
#include <fstream>
#include <random>

#include "evaluation/data/gzip_file.h"
#include "support/run_driver.h"

using Catch::Matchers::Contains;
using grader_test::temp_dir;
namespace fs = std::filesystem;

namespace {

void write_bytes(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The error of reading `file` with `max_bytes`, which must fail.
std::string failure(const fs::path& file, std::size_t max_bytes) {
  const grader::gzip_content content = grader::read_gzip_file(file, max_bytes);
  CHECK_FALSE(content.bytes);
  CHECK_THAT(content.error, Contains(file.string()));
  return content.error;
}

}  // namespace

TEST_CASE("a gzip copy inflates to the bytes it was made from", "[grader][gzip]") {
  temp_dir dir("gzip_copy");
  std::mt19937 random(7);
  std::string raw(300000, '\0');  // mostly zeros, like an image's background, and some noise
  for (std::size_t i = 0; i < raw.size(); i += 7) raw[i] = char(random());
  write_bytes(dir.path / "color.f32", raw);
  grader::write_gzip_copy(dir.path / "color.f32", grader::gzip_name(dir.path / "color.f32"));
  const fs::path packed = dir.path / "color.f32.gz";
  REQUIRE(fs::exists(packed));
  CHECK(fs::file_size(packed) < raw.size() / 2);
  const grader::gzip_content content = grader::read_gzip_file(packed, raw.size());
  REQUIRE(content.bytes);
  CHECK(*content.bytes == raw);
  CHECK(content.error.empty());

  write_bytes(dir.path / "empty", "");
  grader::write_gzip_copy(dir.path / "empty", dir.path / "empty.gz");
  const grader::gzip_content empty = grader::read_gzip_file(dir.path / "empty.gz", 0);
  REQUIRE(empty.bytes);
  CHECK(empty.bytes->empty());
}

TEST_CASE("a gzip file that inflates past the bound, or is not one whole gzip stream, is an error naming it",
          "[grader][gzip]") {
  temp_dir dir("gzip_bad");
  write_bytes(dir.path / "zeros", std::string(16 << 20, '\0'));
  grader::write_gzip_copy(dir.path / "zeros", dir.path / "bomb.gz");
  REQUIRE(fs::file_size(dir.path / "bomb.gz") < 64 << 10);  // 16 MiB in a few KiB
  CHECK_THAT(failure(dir.path / "bomb.gz", 1 << 20), Contains("inflates to more than 1048576 bytes"));
  CHECK(grader::read_gzip_file(dir.path / "bomb.gz", 1 << 20).over_bound);
  CHECK(grader::read_gzip_file(dir.path / "bomb.gz", 16 << 20).bytes);

  const std::string packed = bytes_of(dir.path / "bomb.gz");
  write_bytes(dir.path / "text.gz", "not compressed at all\n");
  CHECK_THAT(failure(dir.path / "text.gz", 1 << 20), Contains("is not a valid gzip file"));
  std::string corrupt = packed;
  for (std::size_t i = 20; i < corrupt.size() - 8; i += 5) corrupt[i] = char(corrupt[i] ^ 0x5a);
  write_bytes(dir.path / "corrupt.gz", corrupt);
  CHECK_THAT(failure(dir.path / "corrupt.gz", 16 << 20), Contains("is not a valid gzip file"));
  write_bytes(dir.path / "truncated.gz", packed.substr(0, packed.size() / 2));
  CHECK_THAT(failure(dir.path / "truncated.gz", 16 << 20), Contains("is truncated"));
  write_bytes(dir.path / "trailing.gz", packed + "more");
  CHECK_THAT(failure(dir.path / "trailing.gz", 16 << 20), Contains("holds data after the end of its gzip stream"));
  CHECK_THAT(failure(dir.path / "missing.gz", 16 << 20), Contains("is missing"));
  CHECK_FALSE(grader::read_gzip_file(dir.path / "corrupt.gz", 16 << 20).over_bound);
}
