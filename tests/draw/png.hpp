// A small PNG reader for the browser tests: 8-bit RGB or RGBA, not interlaced (what Chromium's
// --screenshot writes), inflated with zlib and unfiltered by the five PNG filters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace qc::test {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes a pixel, rows top to bottom
  Rgb at(int x, int y) const;     // outside the image: black
};

// Throws std::runtime_error on a file it cannot read.
Image read_png(const std::string& path);

}  // namespace qc::test
