#include "test_zip.h"

#include <zlib.h>

#include <fstream>
#include <stdexcept>

namespace {

std::uint32_t crc32(const std::string& data) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : data) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void u16(std::string& out, std::uint32_t v) {
  out += char(v & 0xFF);
  out += char((v >> 8) & 0xFF);
}
void u32(std::string& out, std::uint32_t v) {
  u16(out, v & 0xFFFF);
  u16(out, v >> 16);
}

// Raw deflate (no zlib header), as a zip entry holds it.
std::string deflate_raw(const std::string& data) {
  z_stream z{};
  if (deflateInit2(&z, 9, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw std::runtime_error("deflateInit2");
  std::string out(deflateBound(&z, uLong(data.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = uInt(data.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

}  // namespace

void write_test_zip(const std::filesystem::path& file, const std::vector<test_zip_entry>& entries) {
  std::string body, directory;
  for (const test_zip_entry& e : entries) {
    const std::uint32_t offset = std::uint32_t(body.size());
    const std::uint32_t crc = crc32(e.content);
    const std::uint32_t flags = e.encrypted ? 1 : 0;
    const std::string data = e.deflated ? deflate_raw(e.content) : e.content;
    const std::uint32_t method = e.deflated ? 8 : 0;
    u32(body, 0x04034b50u);
    u16(body, 20);
    u16(body, flags);
    u16(body, method);
    u16(body, 0);       // time
    u16(body, 0x5821);  // date
    u32(body, crc);
    u32(body, std::uint32_t(data.size()));
    u32(body, std::uint32_t(e.content.size()));
    u16(body, std::uint32_t(e.name.size()));
    u16(body, 0);
    body += e.name + data;

    u32(directory, 0x02014b50u);
    u16(directory, (3u << 8) | 20u);  // made by Unix
    u16(directory, 20);
    u16(directory, flags);
    u16(directory, method);
    u16(directory, 0);
    u16(directory, 0x5821);
    u32(directory, crc);
    u32(directory, std::uint32_t(data.size()));
    u32(directory, std::uint32_t(e.claimed_size >= 0 ? e.claimed_size : e.content.size()));
    u16(directory, std::uint32_t(e.name.size()));
    u16(directory, 0);
    u16(directory, 0);
    u16(directory, 0);
    u16(directory, 0);
    u32(directory, e.unix_mode << 16);
    u32(directory, offset);
    directory += e.name;
  }
  std::string end;
  u32(end, 0x06054b50u);
  u16(end, 0);
  u16(end, 0);
  u16(end, std::uint32_t(entries.size()));
  u16(end, std::uint32_t(entries.size()));
  u32(end, std::uint32_t(directory.size()));
  u32(end, std::uint32_t(body.size()));
  u16(end, 0);
  std::ofstream out(file, std::ios::binary);
  out << body << directory << end;
}
