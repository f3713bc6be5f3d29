#pragma once
// RGB images: read back from GL, written to and read from PNG (stb_image_write, stb_image).

#include <cstdint>
#include <string>
#include <vector>

namespace app {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< row-major from the top row, 3 bytes a pixel

  const std::uint8_t* at(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x); }
};

// Reads the bound read framebuffer's colour (0, 0, width, height), flipped to top-down rows.
Image readPixels(int width, int height);

// Empty on success, else why not.
std::string writePng(const std::string& path, const Image& image);
// Empty image (width 0) when the file cannot be read.
Image readPng(const std::string& path);

}  // namespace app
