#include "evaluation/data/gzip_file.h"

#include <zlib.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace grader {
namespace fs = std::filesystem;

namespace {

// windowBits for deflateInit2 and inflateInit2: the largest window, with gzip's header and trailer.
constexpr int gzip_window_bits = 16 + MAX_WBITS;
constexpr std::size_t chunk = 1 << 16;

}  // namespace

fs::path gzip_name(const fs::path& file) { return fs::path(file.string() + ".gz"); }

void write_gzip_copy(const fs::path& from, const fs::path& to) {
  std::ifstream in(from, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + from.string());
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error("cannot read " + from.string());

  z_stream zs{};
  if (deflateInit2(&zs, Z_BEST_COMPRESSION, Z_DEFLATED, gzip_window_bits, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib cannot compress " + from.string());
  std::string packed(deflateBound(&zs, uLong(raw.size())), '\0');
  zs.next_in = reinterpret_cast<Bytef*>(raw.data());
  zs.avail_in = uInt(raw.size());
  zs.next_out = reinterpret_cast<Bytef*>(packed.data());
  zs.avail_out = uInt(packed.size());
  const int status = deflate(&zs, Z_FINISH);
  packed.resize(zs.total_out);
  deflateEnd(&zs);
  if (status != Z_STREAM_END) throw std::runtime_error("zlib cannot compress " + from.string());

  std::ofstream out(to, std::ios::binary | std::ios::trunc);
  out.write(packed.data(), std::streamsize(packed.size()));
  out.close();
  if (!out) throw std::runtime_error("cannot write " + to.string());
}

gzip_content read_gzip_file(const fs::path& file, std::size_t max_bytes) {
  gzip_content result;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    result.error = file.string() + " is missing or cannot be read";
    return result;
  }
  z_stream zs{};
  if (inflateInit2(&zs, gzip_window_bits) != Z_OK) {
    result.error = "zlib cannot inflate " + file.string();
    return result;
  }
  std::string out, why;
  std::vector<char> input(chunk), output(chunk);
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    if (zs.avail_in == 0) {
      in.read(input.data(), chunk);
      zs.next_in = reinterpret_cast<Bytef*>(input.data());
      zs.avail_in = uInt(in.gcount());
      if (in.bad()) {
        why = " cannot be read";
        break;
      }
    }
    zs.next_out = reinterpret_cast<Bytef*>(output.data());
    zs.avail_out = chunk;
    status = inflate(&zs, Z_NO_FLUSH);
    if (status != Z_OK && status != Z_STREAM_END) {
      // Z_BUF_ERROR: no progress with the input at its end.
      why = status == Z_BUF_ERROR ? " is truncated (its gzip stream does not end)"
                                  : " is not a valid gzip file (" +
                                        (zs.msg ? std::string(zs.msg) : "zlib error " + std::to_string(status)) + ")";
      break;
    }
    const std::size_t produced = chunk - zs.avail_out;
    if (out.size() + produced > max_bytes) {
      why = " inflates to more than " + std::to_string(max_bytes) + " bytes";
      result.over_bound = true;
      break;
    }
    out.append(output.data(), produced);
  }
  inflateEnd(&zs);
  if (why.empty() && (zs.avail_in > 0 || in.peek() != std::ifstream::traits_type::eof()))
    why = " holds data after the end of its gzip stream";
  if (why.empty()) {
    result.bytes = std::move(out);
  } else {
    result.error = file.string() + why;
  }
  return result;
}

}  // namespace grader
