#version 450
// The bench's baseline for ACO's statistics (issue 25): the floor an app draws anyway, whatever
// srefl adds to it. One light, Lambert diffuse plus a GGX specular lobe (Smith-Schlick
// visibility, Schlick Fresnel), albedo / tangent-space normal / ORM (occlusion, roughness,
// metallic) textures, and a 3x3 PCF lookup of the light's shadow map (9 depth-compare taps).
// Drawn with the full-screen triangle (floor/fullscreen.vert.glsl): the floor point comes from
// gl_FragCoord, as the map pass's does. Not part of the drop-in library: a cost reference only.

layout(std140, binding = 0) uniform PbrFloor {
    vec4 floor_rect;         // xz of the viewport's corners: x0, z0, x1, z1
    vec4 viewport;           // width, height, 1/width, 1/height
    vec4 light_position;     // xyz; w unused
    vec4 light_colour;       // rgb intensity
    vec4 eye;                // xyz camera position
    vec4 uv_scale;           // xy texture repeats per unit of floor
    mat4 light_clip;         // floor point to the shadow map's clip space
    vec4 shadow_texel;       // xy one texel of the shadow map
};
layout(binding = 1) uniform sampler2D albedo_map;
layout(binding = 2) uniform sampler2D normal_map;
layout(binding = 3) uniform sampler2D orm_map;
layout(binding = 4) uniform sampler2DShadow shadow_map;

layout(location = 0) out vec4 colour;

const float kPi = 3.14159265;

float shadow_pcf(vec3 p) {
    vec4 c = light_clip * vec4(p, 1.0);
    vec3 s = c.xyz / c.w * 0.5 + 0.5;
    float lit = 0.0;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) lit += texture(shadow_map, vec3(s.xy + vec2(i, j) * shadow_texel.xy, s.z));
    return lit / 9.0;
}

void main() {
    vec2 t = gl_FragCoord.xy * viewport.zw;
    vec3 p = vec3(mix(floor_rect.x, floor_rect.z, t.x), 0.0, mix(floor_rect.y, floor_rect.w, t.y));
    vec2 uv = p.xz * uv_scale.xy;

    vec3 albedo = texture(albedo_map, uv).rgb;
    vec3 orm = texture(orm_map, uv).rgb;
    vec2 nxy = texture(normal_map, uv).rg * 2.0 - 1.0;
    // The floor's tangent frame is fixed: tangent +x, bitangent +z, normal +y.
    vec3 n = normalize(vec3(nxy.x, sqrt(max(1.0 - dot(nxy, nxy), 0.0)), nxy.y));
    float roughness = max(orm.g, 0.04), metallic = orm.b;

    vec3 to_light = light_position.xyz - p;
    float d2 = dot(to_light, to_light);
    vec3 l = to_light * inversesqrt(d2);
    vec3 v = normalize(eye.xyz - p);
    vec3 h = normalize(l + v);
    float nl = max(dot(n, l), 0.0), nv = max(dot(n, v), 1e-4), nh = max(dot(n, h), 0.0), vh = max(dot(v, h), 0.0);

    float a = roughness * roughness, a2 = a * a;
    float dd = nh * nh * (a2 - 1.0) + 1.0;
    float D = a2 / (kPi * dd * dd);
    float k = (roughness + 1.0) * (roughness + 1.0) / 8.0;
    float V = 1.0 / ((nl * (1.0 - k) + k) * (nv * (1.0 - k) + k) * 4.0);
    vec3 f0 = mix(vec3(0.04), albedo, metallic);
    vec3 F = f0 + (1.0 - f0) * pow(1.0 - vh, 5.0);
    vec3 diffuse = (1.0 - F) * (1.0 - metallic) * albedo / kPi;
    vec3 radiance = light_colour.rgb / d2 * nl * shadow_pcf(p);
    colour = vec4((diffuse + D * V * F) * radiance + 0.03 * albedo * orm.r, 1.0);
}
