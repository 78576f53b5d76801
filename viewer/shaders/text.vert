// text.vert — overlay glyph quads in pixel coordinates (origin top left).
layout(location = 0) in vec2 in_pixel;
layout(location = 1) in vec2 in_glyph;  // font atlas texture coordinates
uniform vec2 viewport_size;
out vec2 glyph_uv;
void main() {
    glyph_uv = in_glyph;
    vec2 ndc = in_pixel / viewport_size * 2.0 - 1.0;
    gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
