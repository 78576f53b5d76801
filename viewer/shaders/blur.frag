// blur.frag — one direction of a separable 9-tap Gaussian blur (σ ≈ 2 pixels), run twice
// (horizontal, vertical) over the SSAO and selection-halo images (thesis §4.4).
uniform sampler2D source;
uniform ivec2 direction;  // (1, 0) or (0, 1)
out vec4 out_colour;
void main() {
    const float weights[5] = float[5](0.2270, 0.1945, 0.1216, 0.0540, 0.0162);
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(source, 0) - 1;
    vec4 sum = weights[0] * texelFetch(source, pixel, 0);
    for (int i = 1; i < 5; ++i) {
        sum += weights[i] * texelFetch(source, clamp(pixel + i * direction, ivec2(0), last), 0);
        sum += weights[i] * texelFetch(source, clamp(pixel - i * direction, ivec2(0), last), 0);
    }
    out_colour = sum;
}
