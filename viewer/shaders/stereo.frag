// stereo.frag — composes the two eyes' images (thesis §4.6): side by side (each eye squeezed into
// half the width), top and bottom (half the height; left eye on top), or a red/cyan anaglyph
// (red from the left eye, green and blue from the right).
uniform sampler2D left_eye;
uniform sampler2D right_eye;
uniform int mode;  // 1 side by side, 2 top and bottom, 3 anaglyph
in vec2 screen_uv;
out vec4 out_colour;
void main() {
    vec2 uv = screen_uv;
    if (mode == 1) {
        out_colour = uv.x < 0.5 ? texture(left_eye, vec2(2.0 * uv.x, uv.y))
                                : texture(right_eye, vec2(2.0 * uv.x - 1.0, uv.y));
    } else if (mode == 2) {
        out_colour = uv.y >= 0.5 ? texture(left_eye, vec2(uv.x, 2.0 * uv.y - 1.0))
                                 : texture(right_eye, vec2(uv.x, 2.0 * uv.y));
    } else {
        vec3 left = texture(left_eye, uv).rgb, right = texture(right_eye, uv).rgb;
        out_colour = vec4(left.r, right.g, right.b, 1.0);
    }
}
