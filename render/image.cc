#include "towsim/render/image.h"

#include <charconv>
#include <stdexcept>

// The one translation unit that compiles stb_image_write.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO_FOPEN_WARNINGS
#include <stb/stb_image_write.h>

namespace towsim::render {

void WritePng(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3u * static_cast<std::size_t>(image.width) * image.height) {
    throw std::runtime_error(path + ": cannot write an empty or inconsistent image");
  }
  if (stbi_write_png(path.c_str(), image.width, image.height, 3, image.rgb.data(),
                     3 * image.width) == 0) {
    throw std::runtime_error(path + ": cannot write the PNG file");
  }
}

void ParseImageSize(const std::string& text, int* width, int* height) {
  const std::size_t x = text.find('x');
  int w = 0, h = 0;
  auto parse = [](const std::string& s, int* v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), *v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  if (x == std::string::npos || !parse(text.substr(0, x), &w) || !parse(text.substr(x + 1), &h)) {
    throw std::invalid_argument("--size: expected WIDTHxHEIGHT such as 1280x720, got '" + text +
                                "'");
  }
  if (w < 16 || h < 16 || w > 8192 || h > 8192) {
    throw std::invalid_argument("--size: width and height must be in [16, 8192], got '" + text +
                                "'");
  }
  *width = w;
  *height = h;
}

}  // namespace towsim::render
