// halo.frag — the selection halo (thesis §4.4, figure 18). The selected objects were drawn alone
// into selection_depth. For each pixel the neighbourhood is searched (with a step larger than
// one, blurred afterwards) for selected pixels at a depth smaller than or equal to the scene's
// depth here; the smallest distance to one gives the atmosphere-like shell, distance 0 (the
// pixel shows a selected object) a highlight.
uniform sampler2D scene_depth;
uniform sampler2D selection_depth;
uniform int search_radius;  // pixels
uniform int search_step;    // pixels between samples

out vec4 out_halo;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 last = textureSize(scene_depth, 0) - 1;
    float here = texelFetch(scene_depth, pixel, 0).r;
    float selected_here = texelFetch(selection_depth, pixel, 0).r;
    if (selected_here < 1.0 && selected_here <= here + 1e-6) {
        out_halo = vec4(0.35);
        return;
    }
    float nearest = float(search_radius + 1);
    for (int y = -search_radius; y <= search_radius; y += search_step) {
        for (int x = -search_radius; x <= search_radius; x += search_step) {
            float distance = length(vec2(x, y));
            if (distance >= nearest)
                continue;
            float d = texelFetch(selection_depth, clamp(pixel + ivec2(x, y), ivec2(0), last), 0).r;
            if (d < 1.0 && d <= here + 1e-6)
                nearest = distance;
        }
    }
    out_halo = vec4(nearest > float(search_radius) ? 0.0 : 0.9 * (1.0 - nearest / float(search_radius + 1)));
}
