// The floor map pass (map.frag.glsl) drawn in runs, for a driver that caps the loop iterations of
// one fragment (Mesa's llvmpipe: 65535 in all, nested or not; host/gl/loop_budget.hpp). Each
// draw takes a run of the pixel's samples, in map.frag.glsl's order (the lattice's, then the edge
// grid's, b outer and a inner), and carries its sums on from the previous draw's state texel: the
// floats add in the same order, so the map equals map.frag.glsl's to the bit.
// A budget that still runs out is never silent: the state's count minimum becomes -1 and the last
// draw writes E = -1 (E >= 0 otherwise), which the host refuses (host/gl/map_pass.cpp).
// The census: with srefl_map_census > 0 a draw counts, after its run, the loop passes the cap
// left it (every trip where the driver has no cap) and writes that count.
// Host inputs: as map.frag.glsl, and these plain uniforms (the host's own GL 3.3 pass):
//   srefl_map_runs    x, y: lattice samples [x, y) of this draw; z, w: edge samples [z, w)
//   srefl_map_last    1 on the last draw: write E, not the state
//   srefl_map_two     2 (a trip count the compiler cannot fold: the budget's witness)
//   srefl_map_census  the counting loop's trips: 0 in a map's draws, more than any cap in the census
//   srefl_map_state   the previous draw's state (RGBA32F, on the host's kUnitMapState): x the
//                     lattice's weighted sum, y and z the lit-term count's min and max, w the edge
//                     grid's sum
//   srefl_map_which   its second texel (RG32F, on kUnitMapState + 1): the min and max of which
//                     terms are lit (floor/floor_term.glsl)

#include "floor/map_grid.glsl"

uniform ivec4 srefl_map_runs;
uniform int srefl_map_last;
uniform int srefl_map_two;
uniform int srefl_map_census;
uniform sampler2D srefl_map_state;
uniform sampler2D srefl_map_which;

layout(location = 0) out vec4 srefl_frag_state;
layout(location = 1) out vec4 srefl_frag_which;

void main() {
    vec2 pixel = floor(gl_FragCoord.xy);
    vec4 state = texelFetch(srefl_map_state, ivec2(pixel), 0);
    vec2 which = texelFetch(srefl_map_which, ivec2(pixel), 0).xy;
    const int k = SREFL_HOST_BASE_SUBSAMPLES, m = SREFL_HOST_EDGE_SUBSAMPLES;
    for (int i = srefl_map_runs.x; i < srefl_map_runs.y; ++i) {
        int a = i % (k + 1), b = i / (k + 1);
        vec3 E = srefl_floor_reflected_terms(srefl_floor_point(pixel + vec2(a, b) / float(k)));
        float w = (a == 0 || a == k ? 0.5 : 1.0) * (b == 0 || b == k ? 0.5 : 1.0);
        state.x += w * E.x;
        state.yz = vec2(min(state.y, E.y), max(state.z, E.y));
        which = vec2(min(which.x, E.z), max(which.y, E.z));
    }
    bool edge = state.y != state.z || which.x != which.y;
    if (edge) {
        for (int i = srefl_map_runs.z; i < srefl_map_runs.w; ++i) {
            int a = i % m, b = i / m;
            state.w += srefl_floor_reflected(srefl_floor_point(pixel + (vec2(a, b) + 0.5) / float(m)));
        }
    }
    int passes = 0;
    for (int i = 0; i < srefl_map_two; ++i) ++passes;  // 1 where the budget ran out above
    if (passes != srefl_map_two || state.y < 0.0) state.y = -1.0;
    int left = 0;
    for (int i = 0; i < srefl_map_census; ++i) ++left;
    float E = state.y < 0.0 ? -1.0 : edge ? state.w / float(m * m) : state.x / float(k * k);
    srefl_frag_state = srefl_map_census > 0 ? vec4(float(left), state.x, 0.0, 1.0)
                     : srefl_map_last == 1  ? vec4(E, 0.0, 0.0, 1.0)
                                            : state;
    srefl_frag_which = vec4(which, 0.0, 1.0);
}
