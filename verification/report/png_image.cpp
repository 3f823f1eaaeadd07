// Implementation of png_image.hpp on libpng's simplified read API.
#include "png_image.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace wcbsmpm::verification {

bool has_png_signature(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<png_byte, 8> head{};
  if (!in.read(reinterpret_cast<char*>(head.data()), head.size())) return false;
  return png_sig_cmp(head.data(), 0, head.size()) == 0;
}

RgbaImage read_png(const std::filesystem::path& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  // libpng frees the image on failure; the guard covers a throw between the two calls (bad_alloc).
  struct Guard {
    png_image* p;
    ~Guard() { png_image_free(p); }
  } guard{&image};
  const auto fail = [&](const char* stage) {
    return std::runtime_error(path.string() + ": " + stage + ": " + image.message);
  };
  if (png_image_begin_read_from_file(&image, path.c_str()) == 0) throw fail("cannot read the PNG header");
  image.format = PNG_FORMAT_RGBA;
  RgbaImage img{static_cast<int>(image.width), static_cast<int>(image.height),
                std::vector<std::uint8_t>(PNG_IMAGE_SIZE(image))};
  // Row stride 0: packed rows, top to bottom; no background, so alpha is kept as it is.
  if (png_image_finish_read(&image, nullptr, img.rgba.data(), 0, nullptr) == 0)
    throw fail("cannot decode the PNG");
  return img;
}

ColourStatistics colour_statistics(const RgbaImage& image) {
  std::unordered_map<std::uint32_t, std::size_t> histogram;
  const std::size_t n = image.rgba.size() / 4;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = &image.rgba[4 * i];
    ++histogram[(std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
                p[3]];
  }
  std::size_t dominant = 0;
  for (const auto& [c, k] : histogram) dominant = std::max(dominant, k);
  return {histogram.size(), n == 0 ? 0.0 : 1.0 - static_cast<double>(dominant) / static_cast<double>(n)};
}

}  // namespace wcbsmpm::verification
