// The reflection point of a horizontal disc drawn from its characteristic points
// (floor/circle_patches.glsl), for the occlusion hook: the crossing of F -> Lv with the plane that
// L and its virtual light Lv mirror each other in (through their midpoint, normal L - Lv), so the
// pass needs neither the disc's center nor its normal. srefl_mirror_reflection_point's
// crossing, with the virtual light the pass already holds. Returns (S, 1), or (0, 0): none.
vec4 srefl_floor_patch_reflection_point(vec3 F, vec3 L, vec3 Lv) {
    vec3 P = 0.5 * (L + Lv), n = L - Lv;
    float sF = dot(F - P, n), sL = dot(Lv - P, n);
    bool crosses = (sF > 0.0 && sL < 0.0) || (sF < 0.0 && sL > 0.0);
    return crosses ? vec4(F + (sF / (sF - sL)) * (Lv - F), 1.0) : vec4(0.0);
}
