// text.frag — bitmap font glyphs: white ink on a half-transparent dark box, readable on any
// background.
uniform sampler2D font_atlas;
in vec2 glyph_uv;
out vec4 out_colour;
void main() {
    float ink = texture(font_atlas, glyph_uv).r;
    out_colour = vec4(vec3(ink), mix(0.5, 1.0, ink));
}
