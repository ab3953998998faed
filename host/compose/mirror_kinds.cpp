#include "compose/mirror_kind.hpp"

namespace srefl::compose {

const std::array<const MirrorKind*, 5>& mirror_kinds() {
    static const std::array<const MirrorKind*, 5> kinds = {&kCircles, &kSpheres, &kPolygons, &kCylinders, &kCones};
    return kinds;
}

}  // namespace srefl::compose
