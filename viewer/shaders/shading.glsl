// shading.glsl — lighting shared by the deferred lighting pass and the transparent planes:
// ambient + two directional lights (Blinn–Phong), shadow maps with 3×3 percentage-closer
// filtering (thesis §4.2, Reeves et al. 1987), and environment mapping of the sky box, the same
// sky the background shows (thesis §4.2): a cube map, built-in or loaded (viewer/sky_box.hpp).
uniform int light_count;
uniform vec3 light_direction[2];  // unit direction the light travels
uniform vec3 light_colour[2];
uniform mat4 light_matrix[2];  // world → shadow map texture space [0, 1]³
uniform sampler2DShadow shadow_map0;
uniform sampler2DShadow shadow_map1;
uniform float shadow_normal_offset;  // world units: one shadow texel, against acne
uniform bool shadows_enabled;
uniform bool environment_enabled;
uniform vec3 eye_position;
uniform float ambient;
uniform samplerCube sky_box;  // on texture unit 8 (Renderer)
uniform bool sky_sun;         // the built-in sky: add the sun of light 0 (it may turn at run time)

// The sky seen along a world direction. Sky box packs are made for the left-handed cube map
// convention, the world is right-handed: sampling (x, y, -z) puts their "front" (+z) ahead of
// the default camera (world -z) and shows every face unmirrored (viewer/sky_box.hpp).
vec3 sky(vec3 direction) {
    vec3 colour = texture(sky_box, vec3(direction.xy, -direction.z)).rgb;
    if (sky_sun && light_count > 0)
        colour += light_colour[0] * pow(max(dot(direction, -light_direction[0]), 0.0), 600.0);
    return colour;
}

float shadow_visibility(sampler2DShadow map, mat4 to_map, vec3 world, vec3 normal) {
    vec3 p = (to_map * vec4(world + normal * shadow_normal_offset, 1.0)).xyz;
    if (any(lessThan(p, vec3(0.0))) || any(greaterThan(p, vec3(1.0))))
        return 1.0;
    vec2 texel = 1.0 / vec2(textureSize(map, 0));
    float sum = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            sum += texture(map, vec3(p.xy + vec2(x, y) * texel, p.z - 0.0005));
    return sum / 9.0;
}

vec3 shade(vec3 world, vec3 normal, vec3 albedo, float specular) {
    vec3 to_eye = normalize(eye_position - world);
    vec3 colour = ambient * albedo;
    for (int i = 0; i < light_count; ++i) {
        vec3 to_light = -light_direction[i];
        float diffuse = max(dot(normal, to_light), 0.0);
        if (diffuse <= 0.0)
            continue;
        float visible = 1.0;
        if (shadows_enabled)
            visible = i == 0 ? shadow_visibility(shadow_map0, light_matrix[0], world, normal)
                             : shadow_visibility(shadow_map1, light_matrix[1], world, normal);
        vec3 halfway = normalize(to_light + to_eye);
        float highlight = specular * pow(max(dot(normal, halfway), 0.0), 48.0);
        colour += visible * light_colour[i] * (albedo * diffuse + vec3(highlight));
    }
    if (environment_enabled)
        colour = mix(colour, sky(reflect(-to_eye, normal)), 0.18);
    return colour;
}
