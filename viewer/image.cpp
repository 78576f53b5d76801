#include "viewer/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "libcompute/runtime/error.hpp"

namespace viper::viewer {

std::array<std::uint8_t, 4> Image::pixel(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height)
        throw Error("pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                    ") outside the image of " + std::to_string(width) + "×" +
                    std::to_string(height));
    const auto* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
    return {p[0], p[1], p[2], p[3]};
}

void save_png(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        throw Error("save_png '" + path + "': the image is empty or inconsistent");
    if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.rgba.data(),
                        image.width * 4))
        throw Error("cannot write the PNG file '" + path + "'");
}

Image load_png(const std::string& path) {
    int width = 0, height = 0, channels = 0;
    const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load(path.c_str(), &width, &height, &channels, 4), stbi_image_free);
    if (!pixels)
        throw Error("cannot read the image '" + path +
                    "': " + (stbi_failure_reason() ? stbi_failure_reason() : "unknown error"));
    Image image;
    image.width = width;
    image.height = height;
    image.rgba.resize(std::size_t(width) * std::size_t(height) * 4);
    std::memcpy(image.rgba.data(), pixels.get(), image.rgba.size());
    return image;
}

Hsv rgb_to_hsv(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8) {
    const float r = float(r8) / 255.f, g = float(g8) / 255.f, b = float(b8) / 255.f;
    const float high = std::max({r, g, b}), low = std::min({r, g, b});
    const float range = high - low;
    Hsv hsv;
    hsv.value = high;
    hsv.saturation = high > 0 ? range / high : 0;
    if (range <= 0)
        return hsv;
    float hue;
    if (high == r)
        hue = (g - b) / range;
    else if (high == g)
        hue = 2.f + (b - r) / range;
    else
        hue = 4.f + (r - g) / range;
    hsv.hue = hue * 60.f;
    if (hsv.hue < 0)
        hsv.hue += 360.f;
    return hsv;
}

}  // namespace viper::viewer
