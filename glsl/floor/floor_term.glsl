// One light x object term of the floor map as the pass sums it: (E, 1 where lit, which term is lit).
// The map pass refines a pixel where the lit count or the sum of the lit terms' weights varies over
// its lattice (glsl/floor/map.frag.glsl): the count alone misses a pixel where one term's patch
// ends as another's begins (two lights over one plate). The weight is a term's own number in
// (1, 2), from its light and its index k among all objects (kinds apart: kind * 512 + k).
// C++ twin: the Terms of host/reference/floor_map.cpp (which there holds an exact hash).
#ifndef SREFL_FLOOR_TERM
#define SREFL_FLOOR_TERM
vec3 srefl_floor_term(float e, int light, int term) {
    float which = 1.0 + fract(float(term) * 0.61803398875 + float(light) * 0.75487766625);
    return e > 0.0 ? vec3(e, 1.0, which) : vec3(e, 0.0, 0.0);
}
#endif
