#include "app/render/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstring>

#include "app/render/gl.h"

namespace app {

Image readPixels(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  const std::size_t row = 3 * static_cast<std::size_t>(width);
  std::vector<std::uint8_t> raw(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  image.rgb.resize(raw.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(image.rgb.data() + row * static_cast<std::size_t>(y),
                raw.data() + row * static_cast<std::size_t>(height - 1 - y), row);
  return image;
}

std::string writePng(const std::string& path, const Image& image) {
  errno = 0;
  if (!stbi_write_png(path.c_str(), image.width, image.height, 3, image.rgb.data(), 3 * image.width)) {
    const int e = errno;
    return "cannot write '" + path + "'" + (e ? std::string(": ") + std::strerror(e) : std::string());
  }
  return {};
}

Image readPng(const std::string& path) {
  Image image;
  int channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (!data) return Image{};
  image.rgb.assign(data, data + 3 * static_cast<std::size_t>(image.width) * image.height);
  stbi_image_free(data);
  return image;
}

}  // namespace app
