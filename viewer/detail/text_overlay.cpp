#include "viewer/detail/text_overlay.hpp"

#include <cstdint>

#include <glm/glm.hpp>

#include "viewer/detail/bitmap_font.hpp"

namespace viper::viewer::detail {

namespace {

// The font atlas: 16 × 6 cells of 6 × 8 texels (a glyph and a blank column and row) for the
// characters 32..127.
constexpr int kCellWidth = kGlyphWidth + 1, kCellHeight = kGlyphHeight + 1;
constexpr int kAtlasWidth = 16 * kCellWidth, kAtlasHeight = 6 * kCellHeight;

}  // namespace

TextOverlay::TextOverlay() {
    glGenVertexArrays(1, &vao_);
    std::vector<std::uint8_t> texels(std::size_t{kAtlasWidth} * kAtlasHeight, 0);
    for (int c = 32; c < 128; ++c) {
        const auto rows = glyph(static_cast<char>(c));
        const int cx = (c - 32) % 16 * kCellWidth, cy = (c - 32) / 16 * kCellHeight;
        for (int y = 0; y < kGlyphHeight; ++y)
            for (int x = 0; x < kGlyphWidth; ++x)
                if (rows[y] & (1 << (kGlyphWidth - 1 - x)))
                    texels[(cy + y) * kAtlasWidth + cx + x] = 255;
    }
    glGenTextures(1, &font_);
    glBindTexture(GL_TEXTURE_2D, font_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kAtlasWidth, kAtlasHeight, 0, GL_RED, GL_UNSIGNED_BYTE,
                 texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

TextOverlay::~TextOverlay() {
    if (vertices_)
        glDeleteBuffers(1, &vertices_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteTextures(1, &font_);
}

void TextOverlay::draw(const std::vector<std::string>& lines, GLuint framebuffer, int width,
                       int height) {
    if (lines.empty())
        return;
    constexpr float scale = 2.f;
    constexpr float atlas_w = kAtlasWidth, atlas_h = kAtlasHeight;
    std::vector<float> vertices;  // x, y, u, v per vertex, six per glyph
    float y = 4.f;
    for (const auto& line : lines) {
        float x = 4.f;
        for (char raw : line) {
            const int code = static_cast<unsigned char>(raw);
            const int c = (code < 32 || code > 126) ? '?' : code;
            const float u0 = float((c - 32) % 16 * kCellWidth) / atlas_w;
            // The glyph's row in the atlas: integer division intended.
            const float v0 =
                float((c - 32) / 16 * kCellHeight) /  // NOLINT(bugprone-integer-division)
                atlas_h;
            const float u1 = u0 + kCellWidth / atlas_w, v1 = v0 + kCellHeight / atlas_h;
            const float x1 = x + kCellWidth * scale, y1 = y + kCellHeight * scale;
            const float quad[6][4] = {{x, y, u0, v0},  {x1, y, u1, v0},  {x, y1, u0, v1},
                                      {x1, y, u1, v0}, {x1, y1, u1, v1}, {x, y1, u0, v1}};
            for (const auto& vertex : quad)
                vertices.insert(vertices.end(), vertex, vertex + 4);
            x = x1;
        }
        y += kCellHeight * scale + 2.f;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glBindVertexArray(vao_);
    if (!vertices_)
        glGenBuffers(1, &vertices_);
    glBindBuffer(GL_ARRAY_BUFFER, vertices_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STREAM_DRAW);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, nullptr);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, reinterpret_cast<const void*>(8));
    glEnableVertexAttribArray(1);
    program_.use();
    program_.set("viewport_size", glm::vec2(width, height));
    program_.set("font_atlas", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, font_);
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size() / 4));
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace viper::viewer::detail
