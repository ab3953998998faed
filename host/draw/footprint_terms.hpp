// Draw only where there is light (issue 15): a pass's draw list split into what takes the full
// floor (every light's direct irradiance, the objects some light gives an unbounded patch: the
// exact sphere, cylinders, a polygon under a sized light, a steep disc) and one term per
// light x object whose patch is bounded, each to be drawn over its footprint polygon
// (ref::patch_footprint) with additive blending. GL-free.
#pragma once
#include "draw/draw_list.hpp"
#include "shader_interface.hpp"

#include <functional>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <vector>

namespace srefl {

// One bounded object's terms, every light's, over one footprint: the convex hull of its
// per-light footprints. A pass draws the full floor (FootprintSplit::full_floor), then adds
// each of these over its footprint.
struct FootprintTerm {
    DrawList drawn;                   // every light, the object alone
    std::vector<glm::dvec2> corners;  // the footprint (x, z), world coordinates, at most kMaxFootprintCorners
};

struct FootprintSplit {
    DrawList full_floor;               // every light of the input, the objects left to the full floor
    std::vector<FootprintTerm> terms;  // the rest, one an object
};

// The margin a pass adds beyond a term's lit region [scene units], from its tight footprint
// (margin 0): e.g. one pixel's floor size for a filtered edge. A negative margin sends the term
// to the full floor (the full-screen route through the same targets, for comparisons).
using FootprintMargin = std::function<double(const std::vector<glm::dvec2>& tight)>;

// An object goes to the terms when every light that reaches it (nonzero reflectance and
// intensity, ref::reflection_reach) gives it a footprint, and their hull has at most
// kMaxFootprintCorners corners; lights that do not reach it add zero (the shader's own tests).
// Objects keep their order; horizontal circles stay first.
FootprintSplit split_footprints(const DrawList& drawn, Method method, const FootprintMargin& margin);

// Whether a pass of this variant may draw by footprints: each term alone over its footprint is
// the one-pass floor's sum only when no term reads another object (occlusion, the direct light's
// shadows) and each pixel is shaded once at its center (no filtered edges, no sub-samples or
// shading samples). The one rule of the map pass and the camera view.
bool footprints_apply(const FloorVariant& v);

// The area of a convex polygon clipped to the rectangle [x0, x1] x [z0, z1] (Sutherland-Hodgman):
// a footprint's share of a map.
double clipped_area(std::vector<glm::dvec2> p, double x0, double z0, double x1, double z1);

}  // namespace srefl
