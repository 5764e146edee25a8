// An RGB image in memory and its PNG file (stb_image_write). No GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace towsim::render {

/// 8-bit RGB pixels, rows from the top, no padding: pixel (col, row) at 3 (row · width + col).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;

  const std::uint8_t* Pixel(int col, int row) const {
    return &rgb[3 * (static_cast<std::size_t>(row) * width + col)];
  }
};

/// Writes `image` as a PNG (deterministic bytes for the same pixels). Throws std::runtime_error
/// naming the path if it cannot be written.
void WritePng(const Image& image, const std::string& path);

/// Parses "WxH" (e.g. "1280x720"); both in [16, 8192]. Throws std::invalid_argument saying
/// what is wrong.
void ParseImageSize(const std::string& text, int* width, int* height);

}  // namespace towsim::render
