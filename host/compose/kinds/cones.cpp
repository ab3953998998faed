// Cones' side surfaces (glsl/floor/cones.glsl): the composition's row of the kind. The exact form
// under both methods and any light (a light with a size: the point formula at its center,
// docs/physics.md "Cones"), scaled by Fresnel's factor where it has one; a cone neither blocks nor
// is tested in the floor's occlusion (its hook's point is Fresnel's alone).
#include "compose/mirror_kind.hpp"

namespace srefl::compose {
namespace {

void terms(TermsContext& c) {
    c.text.defines << "#define SREFL_HOST_CONE_COUNT " << c.v.cones << "\n";
    c.text.file("floor/cones.glsl");
}

}  // namespace

const MirrorKind kCones = {
    "cones", "CONE", "cone", &FloorVariant::cones, 4,
    "srefl_cone_reflection_point(F, L, srefl_cone_center[k].xyz, srefl_cone_axis[k].xyz, srefl_cone_center[k].w, "
    "srefl_cone_material[k].y, srefl_cone_axis[k].w)",
    {nullptr, nullptr},
    "floor/fresnel_cone.glsl",
    "srefl_floor_fresnel_cone(%, F, L, srefl_cone_center[k].xyz, srefl_cone_axis[k].xyz, srefl_cone_center[k].w, "
    "srefl_cone_material[k].y, srefl_cone_axis[k].w",
    nullptr, nullptr,
    nullptr, false, true, nullptr, terms, terms,
};

}  // namespace srefl::compose
