#pragma once

// An 8-bit RGB PNG, compressed with zlib. The grader writes its feedback pictures with this, not
// OpenCV's image codecs: loading those (about 130 libraries, GDAL's and GDCM's among them) took
// 0.13 s of CPU at every start of the grader on the course's machine.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace grader {

// rgb: width * height * 3 bytes, row 0 the top row. Throws std::runtime_error naming the file.
void write_png(const std::filesystem::path& file, int width, int height, const std::vector<std::uint8_t>& rgb);

}  // namespace grader
