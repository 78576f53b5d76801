// ssao.frag — screen-space ambient occlusion (thesis §4.4, after Bavoil & Sainz): the depth
// buffer stands in for the scene. For each pixel, samples in the hemisphere around the normal
// (a fixed kernel, rotated per pixel by a small pre-generated random texture, as the thesis
// does instead of random numbers on the GPU) are projected to the screen; a sample counts as
// occluded where the surface stored at its pixel is nearer to the eye than the sample, weighted
// down when that surface is far from the shaded point (range check). Blurred afterwards
// (blur.frag, separable Gaussian).
uniform sampler2D g_position;
uniform sampler2D g_normal;
uniform sampler2D noise;  // 4 × 4 random unit vectors in xy
uniform vec3 kernel[16];  // hemisphere samples (z up), denser near the centre
uniform mat4 view_projection;
uniform vec3 eye_position;
uniform float radius;  // world units
uniform vec2 image_size;

out vec4 out_occlusion;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(g_position, pixel, 0);
    if (position.w == 0.0) {
        out_occlusion = vec4(1.0);
        return;
    }
    vec3 p = position.xyz;
    vec3 n = normalize(texelFetch(g_normal, pixel, 0).xyz);
    vec3 random = vec3(texelFetch(noise, pixel % 4, 0).xy, 0.0);
    vec3 tangent = normalize(random - n * dot(random, n) + vec3(1e-4, 0.0, 0.0));
    vec3 bitangent = cross(n, tangent);
    mat3 tbn = mat3(tangent, bitangent, n);
    float eye_distance = length(p - eye_position);
    float occlusion = 0.0;
    for (int i = 0; i < 16; ++i) {
        vec3 s = p + radius * (tbn * kernel[i]);
        vec4 clip = view_projection * vec4(s, 1.0);
        vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
        if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))))
            continue;
        vec4 stored = texelFetch(g_position, ivec2(uv * image_size), 0);
        if (stored.w == 0.0)
            continue;
        float stored_distance = length(stored.xyz - eye_position);
        float sample_distance = length(s - eye_position);
        float range = smoothstep(0.0, 1.0, radius / max(length(stored.xyz - p), 1e-6));
        occlusion += (stored_distance < sample_distance - 0.02 * radius ? 1.0 : 0.0) * range;
    }
    out_occlusion = vec4(1.0 - occlusion / 16.0);
}
