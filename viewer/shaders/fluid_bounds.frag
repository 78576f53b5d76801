// fluid_bounds.frag — written with blend equation MAX: (−front, back), so the tile keeps the
// smallest front and the largest back depth of all particles covering it.
flat in vec2 depth_range;

layout(location = 0) out vec2 out_range;

void main() {
    out_range = vec2(-depth_range.x, depth_range.y);
}
