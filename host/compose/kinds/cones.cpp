// Cones' side surfaces (glsl/floor/cones.glsl): the composition's row of the kind. The exact form
// under both methods and any light (a light with a size: the point formula at its center,
// docs/physics.md "Cones"); a cone neither blocks nor is tested in the floor's occlusion.
#include "compose/mirror_kind.hpp"

namespace srefl::compose {
namespace {

void terms(TermsContext& c) {
    c.text.defines << "#define SREFL_HOST_CONE_COUNT " << c.v.cones << "\n";
    c.text.file("floor/cones.glsl");
}

}  // namespace

const MirrorKind kCones = {
    "cones", "CONE", "cone", &FloorVariant::cones, -1,
    nullptr, {nullptr, nullptr},
    nullptr, nullptr,
    nullptr, nullptr,
    nullptr, false, true, nullptr, terms, terms,
};

}  // namespace srefl::compose
