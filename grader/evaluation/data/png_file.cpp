#include "evaluation/data/png_file.h"

#include <zlib.h>

#include <fstream>
#include <stdexcept>
#include <string>

namespace grader {

namespace {

void put32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += char((v >> shift) & 0xff);
}

// A chunk: length, type, data, and the CRC of type and data.
void chunk(std::string& out, const char* type, const std::string& data) {
  put32(out, std::uint32_t(data.size()));
  const std::string typed = std::string(type, 4) + data;
  out += typed;
  put32(out, std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
}

}  // namespace

void write_png(const std::filesystem::path& file, int width, int height, const std::vector<std::uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != size_t(width) * height * 3)
    throw std::runtime_error("cannot write " + file.string() + ": not a " + std::to_string(width) + "x" +
                             std::to_string(height) + " RGB image");
  std::string rows;  // each row after its filter type, 0 (none)
  rows.reserve(size_t(width * 3 + 1) * height);
  for (int y = 0; y < height; ++y) {
    rows += '\0';
    rows.append(reinterpret_cast<const char*>(rgb.data()) + size_t(y) * width * 3, size_t(width) * 3);
  }
  uLongf packed_size = compressBound(uLong(rows.size()));
  std::string packed(packed_size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size, reinterpret_cast<const Bytef*>(rows.data()),
                uLong(rows.size()), Z_DEFAULT_COMPRESSION) != Z_OK)
    throw std::runtime_error("cannot compress the picture " + file.string());
  packed.resize(packed_size);

  std::string header;
  put32(header, std::uint32_t(width));
  put32(header, std::uint32_t(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, adaptive filters, no interlace
  std::string png = "\x89PNG\r\n\x1a\n";
  chunk(png, "IHDR", header);
  chunk(png, "IDAT", packed);
  chunk(png, "IEND", "");
  std::ofstream out(file, std::ios::binary);
  out.write(png.data(), std::streamsize(png.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string() + " (is the folder there and writable?)");
}

}  // namespace grader
