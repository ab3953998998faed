// A mirror kind as the composition writes it: one row a kind (compose/kinds/<plural>.cpp), and
// the table of them (mirror_kinds.cpp). shader_compose.cpp's loops read the rows; a kind's own
// choices (its method's term, its sized and filtered forms, its probe form) are its row's writers.
// Every name of a kind's GLSL follows from its plural and its macro stem:
//   glsl/floor/<plural>.glsl: srefl_floor_<plural>, the floor's sum over the kind's objects;
//   glsl/floor/probe_<plural>.glsl: srefl_probe_<plural> (and srefl_probe_inside_<plural>);
//   glsl/floor/blocking_<plural>.glsl: srefl_blocked_by_<plural>, the kind as a blocker;
//   glsl/view/trace_<plural>.glsl: srefl_trace_<plural>, the camera view's ray hits;
//   glsl/view/shadow_<plural>.glsl: srefl_view_<plural>_visibility, the direct light's shadows;
//   SREFL_HOST_<macro>_COUNT, _TERM, _UNBLOCKED, _SHADOW; SREFL_HOST_BLOCKING_<macro>_*.
#pragma once
#include "compose/compose_text.hpp"
#include "draw/floor_variant.hpp"

#include <array>

namespace srefl::compose {

struct MirrorKind {
    const char* plural;  // "circles"
    const char* macro;   // "CIRCLE"
    const char* shape;   // "disc": glsl/lib/segment_meets_<shape>.glsl, <shape>_light_visibility.glsl
    int FloorVariant::*count;
    // The kind's place in FloorVariant's per-kind arrays: fresnel's (every kind), blockers' and
    // tested's (the first four: a cone neither blocks nor is tested in the floor's occlusion, whose
    // scenes the double reference computes).
    int slot;

    // Occlusion (a blocker's size in srefl_blocker: kBlockerVec4s[slot], shader_interface.hpp):
    // S of the kind's hook (an expression of F, L and the object k) and the files that
    // find it (nullptr: none more).
    const char* reflection_point;
    const char* reflection_point_files[2];

    // Fresnel: the factor's file, and its call up to the object's index, % where the term goes.
    const char* fresnel_file;
    const char* fresnel_call;

    // The camera view's shadows: SREFL_HOST_<macro>_SHADOW<shadow_parameters>, the segment test
    // with these arguments after (F, L), or where the light has a size its closed form
    // <shape>_light_visibility. nullptr: hard from the light's center, the shadow file calls the
    // test itself (cylinders, cones: no closed form).
    const char* shadow_args;
    const char* shadow_parameters;

    // Whether the floor's / the probe's terms read the lights' radii (floor/light_sizes.glsl)
    // where some light has a size.
    bool (*floor_reads_light_size)(const FloorVariant& v);
    bool probe_reads_light_size;
    bool probe_inside;  // srefl_probe_inside_<plural>(F): the receiver inside a solid of the kind

    // The occlusion hooks after the kind's own (nullptr: none).
    void (*more_hooks)(const FloorVariant& v, std::ostringstream& defines);
    // The kind's term: its defines and files, before glsl/floor/<plural>.glsl's sum.
    void (*floor_terms)(TermsContext& c);
    void (*probe_terms)(TermsContext& c);

    int count_in(const FloorVariant& v) const { return v.*count; }
};

extern const MirrorKind kCircles, kSpheres, kPolygons, kCylinders, kCones;

// Every kind, in the order the shaders sum them (and the draw list packs them).
const std::array<const MirrorKind*, 5>& mirror_kinds();

}  // namespace srefl::compose
