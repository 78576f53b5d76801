// sky_box.hpp — the sky box of the viewer (thesis §4.2: environment mapping with a sky box): a
// cube map shown on uncovered pixels and reflected by the bodies.
//
// RenderSettings::sky_box names a directory with six face images, or is empty for the built-in
// sky (the procedural gradient below, rendered once into a cube map; the sun of light 0 is added
// by the shader, because the light may turn at run time).
//
// Faces: for each face the first file found of
//   +x: px, posx, right     -x: nx, negx, left      +y: py, posy, top
//   -y: ny, negy, bottom    +z: pz, posz, front     -z: nz, negz, back
// with the extension .png, .jpg or .jpeg, all square and of one size. The axes are those of the
// cube map convention sky box packs are made for (OpenGL/Direct3D cube maps: left-handed, +z
// "front"). The viewer's world is right-handed with y up and the default camera looking along
// -z, so the shader samples (x, y, -z): "front" lies ahead of the default camera, "right" on
// its right (+x), "top" above, and every image appears as drawn, not mirrored.
//
//   const CubeFaces faces = load_sky_box("skies/bay");   // CPU only: decoding, checks
//   SkyBox sky;                                          // GL: the built-in sky
//   sky.use("skies/bay");                                // loads the faces into the cube map
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace viper::viewer {

// The faces in the order of the GL cube map targets: +x, -x, +y, -y, +z, -z.
inline constexpr int kCubeFaces = 6;
inline constexpr const char* kCubeFaceNames[kCubeFaces] = {"+x", "-x", "+y", "-y", "+z", "-z"};

// Six square RGB images (8 bits per channel), top row first, each size × size × 3 bytes.
struct CubeFaces {
    int size = 0;
    std::array<std::vector<std::uint8_t>, kCubeFaces> rgb;
};

// The image files of the six faces in `directory` (names above). Error naming the directory,
// the face and the file names looked for when one is missing.
std::array<std::string, kCubeFaces> sky_box_face_paths(const std::string& directory);

// Decodes the six faces (stb_image). Errors name the file and its face: missing, undecodable,
// not square, or of another size than the +x face.
CubeFaces load_sky_box(const std::string& directory);

// The built-in sky without its sun: a gradient from the ground colour below the horizon through
// the horizon colour to the zenith colour, along the world direction's y. `direction`: unit.
glm::vec3 builtin_sky(const glm::vec3& direction);

// The unit cube-map direction of the texel centre (column, row) of a face of `size` texels,
// rows from the top (GL's cube map face orientation, OpenGL 3.3 §3.8.7, table 3.21).
glm::vec3 cube_face_direction(int face, int column, int row, int size);

// The cube map texture (GL_TEXTURE_CUBE_MAP, linear, seamless): built-in or loaded. Needs a
// current OpenGL context, like Renderer, which holds one.
class SkyBox {
  public:
    static constexpr int kBuiltinSize = 256;  // texels per built-in face edge

    SkyBox();  // the built-in sky
    ~SkyBox();
    SkyBox(const SkyBox&) = delete;
    SkyBox& operator=(const SkyBox&) = delete;

    // Shows the sky box of `directory` (empty: the built-in sky); reloads only when it differs
    // from the one shown. On an error the sky shown stays and the Error propagates.
    void use(const std::string& directory);

    unsigned texture() const { return texture_; }
    bool builtin() const { return directory_.empty(); }
    const std::string& directory() const { return directory_; }

  private:
    unsigned texture_ = 0;
    std::string directory_;
};

}  // namespace viper::viewer
