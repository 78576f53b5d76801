// colour_map.glsl — attribute colouring (thesis §6.2): an attribute value (magnitude for vectors)
// mapped from [value_min, value_max] to a hue, blue (240°) at the minimum to red (0°) at the
// maximum, full saturation and value. The G-buffer stores the normalised value t in [0, 1];
// a negative t means "not coloured" (the material colour is used).
uniform int value_components;  // 0: the group is not coloured; 1..4 components of the attribute
uniform float value_min;
uniform float value_max;

float normalised_value(vec4 raw) {
    if (value_components == 0)
        return -1.0;
    float value = raw.x;
    if (value_components == 2)
        value = length(raw.xy);
    else if (value_components == 3)
        value = length(raw.xyz);
    else if (value_components == 4)
        value = length(raw);
    if (value_max <= value_min)
        return value >= value_max ? 1.0 : 0.0;
    return clamp((value - value_min) / (value_max - value_min), 0.0, 1.0);
}

vec3 hsv_to_rgb(float hue_degrees, float saturation, float value) {
    float h = mod(hue_degrees, 360.0) / 60.0;
    vec3 k = clamp(abs(mod(h + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
    return value * mix(vec3(1.0), k, saturation);
}

vec3 value_colour(float t) {
    return hsv_to_rgb(240.0 * (1.0 - t), 1.0, 1.0);
}
