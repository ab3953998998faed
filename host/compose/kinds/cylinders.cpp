// Cylinders' side surfaces (glsl/floor/cylinders.glsl): the composition's row of the kind.
#include "compose/mirror_kind.hpp"

#include <string>

namespace srefl::compose {
namespace {

// SREFL_HOST_<name>(F, N, L, I, light, k): cylinder k's sized form at the receiver (F, normal N);
// defined only where a light has a size, so a point light's source keeps its exact form's call.
std::string sized_term_define(const char* name, const char* normal) {
    return std::string("#define SREFL_HOST_") + name + "(F, N, L, I, light, k) srefl_cylinder_irradiance_sized(F, " +
           normal + ", L, I, srefl_light_size[light].x, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz, "
                    "srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w, srefl_cylinder_material[k].x)\n";
}

// Cylinders with a concave face (docs/physics.md "Concave faces"): the inner paths' solver, and
// whether their own walls block them.
void concave_faces(TermsContext& c) {
    if (!c.v.concave_cylinders) return;
    c.text.defines << "#define SREFL_HOST_CONCAVE_CYLINDERS 1\n"
                   << "#define SREFL_HOST_SELF_OCCLUSION " << (c.v.self_occlusion ? "true" : "false") << "\n";
    c.text.file("lib/cylinder_inner_irradiance.glsl");
}

// The paper has no construction for a cylinder: the exact form under both methods. A light with
// a size: the sized form (the field's 7-point rule times the rims' strip), under both methods
// too; a point light's source is the one it was.
void terms(TermsContext& c, const char* sized_name, const char* normal) {
    c.text.defines << "#define SREFL_HOST_CYLINDER_COUNT " << c.v.cylinders << "\n";
    c.text.file("lib/cylinder_irradiance_exact.glsl");
    concave_faces(c);
    if (c.v.sized_lights) {
        c.text.defines << sized_term_define(sized_name, normal);
        c.text.file("lib/cylinder_irradiance_sized.glsl");
    }
    c.text.file("floor/cylinders.glsl");
}

void floor_terms(TermsContext& c) { terms(c, "CYLINDER_TERM", "vec3(0.0, 1.0, 0.0)"); }
void probe_terms(TermsContext& c) { terms(c, "CYLINDER_RECEIVER_TERM", "N"); }

// Each inner path's own S (floor/cylinders.glsl), for its occlusion and its Fresnel factor.
void more_hooks(const FloorVariant& v, std::ostringstream& defines) {
    if (v.concave_cylinders)
        defines << unblocked_hook(v, kCylinders, "CYLINDER_PATH", "vec4(S, 1.0)", "(F, L, light, k, e, S)",
                                  "srefl_floor_fresnel_cylinder_path(%, L, S, srefl_cylinder_center[k].xyz, "
                                  "srefl_cylinder_axis[k].xyz");
}

bool always(const FloorVariant&) { return true; }

}  // namespace

const MirrorKind kCylinders = {
    "cylinders", "CYLINDER", "cylinder", &FloorVariant::cylinders, 3,
    "srefl_cylinder_reflection_point(F, L, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz, "
    "srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w)",
    {"lib/cylinder_reflection_point.glsl", nullptr},
    "floor/fresnel_cylinder.glsl",
    "srefl_floor_fresnel_cylinder(%, F, L, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz, "
    "srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w",
    nullptr, nullptr,
    always, true, true, more_hooks, floor_terms, probe_terms,
};

}  // namespace srefl::compose
