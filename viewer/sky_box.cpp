#include "viewer/sky_box.hpp"

#include <stb_image.h>

#include <cmath>
#include <filesystem>
#include <memory>

#include "libcompute/runtime/error.hpp"
#include "viewer/detail/gl.hpp"

namespace viper::viewer {

namespace {

// File names per face, in the order they are looked for (sky_box.hpp).
constexpr const char* kFaceFileNames[kCubeFaces][3] = {
    {"px", "posx", "right"},  {"nx", "negx", "left"},  {"py", "posy", "top"},
    {"ny", "negy", "bottom"}, {"pz", "posz", "front"}, {"nz", "negz", "back"}};
constexpr const char* kExtensions[] = {".png", ".jpg", ".jpeg"};

std::string face_label(int face) {
    return std::string(kCubeFaceNames[face]) + " face (" + kFaceFileNames[face][0] + ")";
}

std::string size_text(int width, int height) {
    return std::to_string(width) + "×" + std::to_string(height);
}

// One cube map from six faces of `size` texels: RGB8 (loaded) or RGB float (built-in).
GLuint make_cube_map(int size, GLenum internal_format, GLenum type,
                     const std::array<const void*, kCubeFaces>& faces) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int face = 0; face < kCubeFaces; ++face)
        glTexImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), 0, GLint(internal_format), size,
                     size, 0, GL_RGB, type, faces[std::size_t(face)]);
    // Linear, no mipmaps: the sky is sampled near one texel per pixel, and in the lighting pass
    // under per-pixel branches, where implicit derivatives (mipmap selection) are undefined.
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 0);
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    return texture;
}

GLuint make_builtin_sky() {
    constexpr int size = SkyBox::kBuiltinSize;
    std::array<std::vector<float>, kCubeFaces> faces;
    std::array<const void*, kCubeFaces> pointers{};
    for (int face = 0; face < kCubeFaces; ++face) {
        auto& texels = faces[std::size_t(face)];
        texels.resize(std::size_t(size) * size * 3);
        for (int row = 0; row < size; ++row)
            for (int column = 0; column < size; ++column) {
                const glm::vec3 c = cube_face_direction(face, column, row, size);
                // The shader samples (x, y, -z) for the world direction (x, y, z).
                const glm::vec3 colour = builtin_sky({c.x, c.y, -c.z});
                float* texel = &texels[(std::size_t(row) * size + column) * 3];
                texel[0] = colour.r;
                texel[1] = colour.g;
                texel[2] = colour.b;
            }
        pointers[std::size_t(face)] = texels.data();
    }
    // Half floats: the gradient without the 8-bit steps of an RGB8 texture.
    return make_cube_map(size, GL_RGB16F, GL_FLOAT, pointers);
}

}  // namespace

std::array<std::string, kCubeFaces> sky_box_face_paths(const std::string& directory) {
    namespace fs = std::filesystem;
    std::error_code error;
    if (!fs::is_directory(directory, error))
        throw Error("sky box '" + directory + "': not a directory");
    std::array<std::string, kCubeFaces> paths;
    for (int face = 0; face < kCubeFaces; ++face) {
        std::string tried;
        for (const char* name : kFaceFileNames[face])
            for (const char* extension : kExtensions) {
                const fs::path path = fs::path(directory) / (std::string(name) + extension);
                if (paths[std::size_t(face)].empty() && fs::is_regular_file(path, error))
                    paths[std::size_t(face)] = path.string();
                tried += (tried.empty() ? "" : ", ") + std::string(name) + extension;
            }
        if (paths[std::size_t(face)].empty())
            throw Error("sky box '" + directory + "': no image for the " + face_label(face) +
                        "; looked for " + tried);
    }
    return paths;
}

CubeFaces load_sky_box(const std::string& directory) {
    const auto paths = sky_box_face_paths(directory);
    CubeFaces faces;
    for (int face = 0; face < kCubeFaces; ++face) {
        const std::string& path = paths[std::size_t(face)];
        int width = 0, height = 0, channels = 0;
        const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
            stbi_load(path.c_str(), &width, &height, &channels, 3), stbi_image_free);
        if (!pixels)
            throw Error("sky box: cannot decode '" + path + "', the " + face_label(face) + ": " +
                        (stbi_failure_reason() ? stbi_failure_reason() : "unknown error"));
        if (width != height)
            throw Error("sky box: '" + path + "', the " + face_label(face) + ", is " +
                        size_text(width, height) + "; faces must be square");
        if (face == 0)
            faces.size = width;
        else if (width != faces.size)
            throw Error("sky box: '" + path + "', the " + face_label(face) + ", is " +
                        size_text(width, height) + ", the " + face_label(0) + " " +
                        size_text(faces.size, faces.size) + "; all faces must have one size");
        faces.rgb[std::size_t(face)].assign(pixels.get(),
                                            pixels.get() + std::size_t(width) * height * 3);
    }
    return faces;
}

glm::vec3 builtin_sky(const glm::vec3& direction) {
    const glm::vec3 zenith{0.22f, 0.42f, 0.80f};
    const glm::vec3 horizon{0.78f, 0.85f, 0.94f};
    const glm::vec3 ground{0.32f, 0.30f, 0.28f};
    const float h = direction.y;
    return h >= 0.f ? glm::mix(horizon, zenith, std::pow(h, 0.6f))
                    : glm::mix(horizon, ground, std::pow(-h, 0.4f));
}

glm::vec3 cube_face_direction(int face, int column, int row, int size) {
    // s, t in [-1, 1] at the texel centre; table 3.21 solved for the direction.
    const float u = 2.f * (float(column) + 0.5f) / float(size) - 1.f;
    const float v = 2.f * (float(row) + 0.5f) / float(size) - 1.f;
    glm::vec3 d;
    switch (face) {
        case 0:
            d = {1.f, -v, -u};
            break;
        case 1:
            d = {-1.f, -v, u};
            break;
        case 2:
            d = {u, 1.f, v};
            break;
        case 3:
            d = {u, -1.f, -v};
            break;
        case 4:
            d = {u, -v, 1.f};
            break;
        case 5:
            d = {-u, -v, -1.f};
            break;
        default:
            throw Error("cube_face_direction: face " + std::to_string(face) + " is not 0..5");
    }
    return glm::normalize(d);
}

SkyBox::SkyBox() {
    // Filtering across face edges (GL 3.2 core): no seams where faces meet.
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    texture_ = make_builtin_sky();
}

SkyBox::~SkyBox() {
    glDeleteTextures(1, &texture_);
}

void SkyBox::use(const std::string& directory) {
    if (directory == directory_)
        return;
    GLuint texture = 0;
    if (directory.empty()) {
        texture = make_builtin_sky();
    } else {
        const CubeFaces faces = load_sky_box(directory);  // throws before anything changes
        std::array<const void*, kCubeFaces> pointers{};
        for (int face = 0; face < kCubeFaces; ++face)
            pointers[std::size_t(face)] = faces.rgb[std::size_t(face)].data();
        texture = make_cube_map(faces.size, GL_RGB8, GL_UNSIGNED_BYTE, pointers);
    }
    glDeleteTextures(1, &texture_);
    texture_ = texture;
    directory_ = directory;
}

}  // namespace viper::viewer
