#include "zip_archive.h"

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

namespace grader {
namespace fs = std::filesystem;

namespace {

std::uint32_t u16(const std::string& b, size_t at) { return std::uint8_t(b[at]) | std::uint8_t(b[at + 1]) << 8; }
std::uint32_t u32(const std::string& b, size_t at) { return u16(b, at) | u16(b, at + 2) << 16; }

// A name that stays inside the extraction folder: relative, no "..", no drive letter.
std::string unsafe_name_reason(const std::string& name) {
  if (name.empty()) return "an empty name";
  if (name[0] == '/' || name[0] == '\\') return "an absolute path";
  if (name.size() >= 2 && name[1] == ':') return "a drive letter";
  for (unsigned char c : name) {
    if (c < 0x20) return "a control character in its name";
  }
  size_t start = 0;
  while (start <= name.size()) {
    size_t end = name.find_first_of("/\\", start);
    if (end == std::string::npos) end = name.size();
    if (name.compare(start, end - start, "..") == 0)
      return "a \"..\" component (it would be written outside the folder)";
    start = end + 1;
  }
  return "";
}

std::string size_text(std::uint64_t bytes) {
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

// The whole file, refused when it is larger than the limit before a byte of it is read.
std::string read_zip_bytes(const fs::path& zip, const std::string& name, const zip_limits& limits) {
  std::error_code error;
  const std::uintmax_t file_bytes = fs::file_size(zip, error);  // before a byte of it is read
  if (error) throw submission_error("cannot read the zip file " + name + ": " + error.message());
  if (file_bytes > limits.total_bytes) {
    throw submission_error(name + " is larger than " + size_text(limits.total_bytes));
  }
  std::ifstream in(zip, std::ios::binary);
  if (!in) throw submission_error("cannot read the zip file " + name);
  std::string bytes(file_bytes, '\0');
  in.read(bytes.data(), std::streamsize(file_bytes));
  bytes.resize(size_t(in.gcount()));  // a file that shrank meanwhile is read as it is now
  return bytes;
}

// The end-of-central-directory record: 22 bytes plus a comment of up to 65535 bytes, at the end.
size_t find_end_record(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 22) throw submission_error(name + " is not a zip file (too short to be one)");
  const size_t lowest = bytes.size() > 22 + 65535 ? bytes.size() - 22 - 65535 : 0;
  for (size_t at = bytes.size() - 22 + 1; at-- > lowest;) {
    if (u32(bytes, at) == 0x06054b50u) return at;
  }
  throw submission_error(name + " is not a readable zip file (no central directory: truncated or corrupt)");
}

struct central_directory {
  std::uint32_t count = 0;  // entries
  size_t offset = 0;
};

// The central directory the end record at eocd names, refused when it is zip64, spanned, outside
// the file or of too many entries.
central_directory directory_of(const std::string& bytes, size_t eocd, const std::string& name,
                               const zip_limits& limits) {
  const std::uint32_t count = u16(bytes, eocd + 10);
  const std::uint32_t directory_size = u32(bytes, eocd + 12);
  const std::uint32_t directory_offset = u32(bytes, eocd + 16);
  if (count == 0xFFFF || directory_offset == 0xFFFFFFFFu) {
    throw submission_error(name +
                           " is a zip64 archive, which the grader does not read; zip the files again "
                           "with a standard tool");
  }
  if (u16(bytes, eocd + 4) != 0 || u16(bytes, eocd + 6) != 0) {
    throw submission_error(name + " is a multi-part (spanned) zip; send a single zip file");
  }
  if (size_t(directory_offset) + directory_size > eocd) {
    throw submission_error(name + " is not a readable zip file (its central directory points outside the file)");
  }
  if (count > limits.entries) {
    throw submission_error(name + " holds " + std::to_string(count) + " entries; at most " +
                           std::to_string(limits.entries) + " are accepted");
  }
  return {count, directory_offset};
}

// Central directory entry i (from 0) at `at`, refused when it is damaged, unsafe, a link,
// encrypted or zip64; `at` moves on to the next entry.
zip_entry read_entry(const std::string& bytes, size_t& at, size_t eocd, std::uint32_t i, const std::string& name) {
  if (at + 46 > eocd || u32(bytes, at) != 0x02014b50u) {
    throw submission_error(name + " is not a readable zip file (entry " + std::to_string(i + 1) + " is damaged)");
  }
  const std::uint32_t made_by_host = u16(bytes, at + 4) >> 8;
  const std::uint32_t flags = u16(bytes, at + 8);
  const std::uint32_t size = u32(bytes, at + 24);
  const std::uint32_t name_length = u16(bytes, at + 28);
  const std::uint32_t extra_length = u16(bytes, at + 30);
  const std::uint32_t comment_length = u16(bytes, at + 32);
  const std::uint32_t external = u32(bytes, at + 38);
  if (at + 46 + name_length > eocd) {
    throw submission_error(name + " is not a readable zip file (entry " + std::to_string(i + 1) + " is damaged)");
  }
  zip_entry entry;
  entry.name = bytes.substr(at + 46, name_length);
  entry.size = size;
  entry.directory = !entry.name.empty() && (entry.name.back() == '/' || entry.name.back() == '\\');
  const std::uint32_t unix_mode = external >> 16;
  entry.symlink = made_by_host == 3 && (unix_mode & S_IFMT) == S_IFLNK;
  entry.encrypted = flags & 1;
  if (const std::string reason = unsafe_name_reason(entry.name); !reason.empty()) {
    throw submission_error(name + ": the entry \"" + entry.name + "\" has " + reason + "; it was not extracted");
  }
  if (entry.symlink) {
    throw submission_error(name + ": the entry \"" + entry.name + "\" is a symbolic link; send the file itself");
  }
  if (entry.encrypted) {
    throw submission_error(name + ": the entry \"" + entry.name + "\" is encrypted; send a zip without a password");
  }
  if (size == 0xFFFFFFFFu) throw submission_error(name + ": the entry \"" + entry.name + "\" is a zip64 entry");
  at += 46 + name_length + extra_length + comment_length;
  return entry;
}

}  // namespace

std::vector<zip_entry> read_zip_directory(const fs::path& zip, const zip_limits& limits) {
  const std::string name = zip.filename().string();
  const std::string bytes = read_zip_bytes(zip, name, limits);
  const size_t eocd = find_end_record(bytes, name);
  const central_directory directory = directory_of(bytes, eocd, name, limits);
  std::vector<zip_entry> entries;
  std::uint64_t total = 0;
  size_t at = directory.offset;
  for (std::uint32_t i = 0; i < directory.count; ++i) {
    zip_entry entry = read_entry(bytes, at, eocd, i, name);
    total += entry.size;
    if (total > limits.total_bytes) {
      throw submission_error(name + " unpacks to more than " + size_text(limits.total_bytes));
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

void extract_zip(const fs::path& zip, const fs::path& into, const sandbox& box, const zip_limits& limits) {
  const std::vector<zip_entry> entries = read_zip_directory(zip, limits);
  const char* unzip = "/usr/bin/unzip";
  if (::access(unzip, X_OK) != 0) {
    throw std::runtime_error("the grader needs the unzip tool for .zip submissions (Debian package \"unzip\")");
  }
  const sandbox_mount archive{fs::absolute(zip), "/in/submission.zip", false};
  const sandbox_mount folder{fs::absolute(into), "/out", true};
  sandbox_request request;
  request.mounts = {archive, folder};
  request.cwd = folder.inside;
  request.limits.wall_s = 60;
  request.limits.cpu_s = 30;
  request.limits.address_space = 1ull << 30;
  request.limits.memory = 1ull << 30;
  request.limits.file_size = limits.total_bytes;
  request.limits.processes = 8;
  // First the real size: every entry unpacked to a pipe, stopped as soon as it is more than the
  // limit, whatever sizes the directory states. Nothing is written to disk until it is known.
  request.argv = {unzip, "-p", box.visible(archive)};
  request.limits.capture_bytes = 4096;
  request.limits.output_kill_bytes = limits.total_bytes;
  const sandbox_outcome measured = box.run(request);
  if (measured.what == sandbox_outcome::kind::output_limit) {
    std::uint64_t stated = 0;
    for (const zip_entry& e : entries) stated += e.size;
    throw submission_error(zip.filename().string() + " unpacks to more than " + size_text(limits.total_bytes) +
                           ", though its directory states " + std::to_string(stated) +
                           " bytes (a damaged or forged zip); it was not extracted");
  }
  request.argv = {unzip, "-qq", "-o", box.visible(archive), "-d", box.visible(folder)};
  request.limits.capture_bytes = 64 * 1024;
  request.limits.output_kill_bytes = 16ull << 20;
  const sandbox_outcome outcome = box.run(request);
  if (outcome.what == sandbox_outcome::kind::not_started) {
    throw std::runtime_error("unzip " + outcome.describe());
  }
  if (!outcome.ok()) {
    std::string message = outcome.err.empty() ? outcome.out : outcome.err;
    if (message.size() > 600) message = message.substr(0, 600) + "...";
    throw submission_error(zip.filename().string() + " could not be unpacked (unzip " + outcome.describe() +
                           (message.empty() ? "" : ": " + message) + ")");
  }
  // Whatever the directory said, only folders and regular files may have come out.
  std::uint64_t total = 0;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(into, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const fs::file_status status = it->symlink_status();
    if (fs::is_directory(status)) continue;
    if (!fs::is_regular_file(status)) {
      throw submission_error(zip.filename().string() + ": \"" + fs::relative(it->path(), into).string() +
                             "\" is not a regular file (a link or a device); it was not accepted");
    }
    total += it->file_size();
  }
  if (error) throw submission_error(zip.filename().string() + " could not be unpacked: " + error.message());
  if (total > limits.total_bytes) {
    throw submission_error(zip.filename().string() + " unpacks to more than " + size_text(limits.total_bytes));
  }
}

}  // namespace grader
