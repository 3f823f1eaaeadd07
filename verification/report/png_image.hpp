// PNG reading for the report test: a thin wrapper over libpng's simplified API, decoding to RGBA pixels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace wcbsmpm::verification {

/// A decoded image, 4 bytes (R, G, B, A) per pixel, rows top to bottom.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;
};

/// Decodes a PNG file of any colour type and bit depth to 8-bit RGBA with libpng, which checks the
/// signature, every chunk's CRC, the chunk order, the zlib stream and the row filters.
/// \throws std::runtime_error with the path and libpng's message.
RgbaImage read_png(const std::filesystem::path& path);

/// True if the file starts with the 8-byte PNG signature (libpng's png_sig_cmp).
bool has_png_signature(const std::filesystem::path& path);

/// Number of distinct RGBA values, and the fraction of pixels that differ from the most common one.
struct ColourStatistics {
  std::size_t distinct = 0;
  double fraction_not_dominant = 0.0;
};
ColourStatistics colour_statistics(const RgbaImage& image);

}  // namespace wcbsmpm::verification
