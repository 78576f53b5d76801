// image.hpp — an RGBA8 image read back from the renderer, top row first, and PNG output.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace viper::viewer {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // 4 bytes per pixel, rows top to bottom

    std::array<std::uint8_t, 4> pixel(int x, int y) const;  // x right, y down from the top left
};

// Writes a PNG (stb_image_write); Error naming the path when it cannot be written.
void save_png(const std::string& path, const Image& image);
// Reads a PNG (or JPEG) as RGBA8 (stb_image); Error naming the path and stb's reason.
Image load_png(const std::string& path);

// Hue in degrees [0, 360) of an RGB colour (0..255 each), saturation and value in [0, 1].
struct Hsv {
    float hue = 0, saturation = 0, value = 0;
};
Hsv rgb_to_hsv(std::uint8_t r, std::uint8_t g, std::uint8_t b);

}  // namespace viper::viewer
