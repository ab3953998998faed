// Spheres (glsl/floor/spheres.glsl): the composition's row of the kind.
#include "compose/mirror_kind.hpp"
#include "shader_interface.hpp"

namespace srefl::compose {
namespace {

const char* const kSphere = "srefl_sphere_center[k].xyz, srefl_sphere_center[k].w, srefl_sphere_material[k].x)";

// A light with a size on the exact, untabulated sphere: the integral over the mirror's normals
// (the paper's sphere keeps the point formula at the light's center; a table has its size built in).
bool sized_exact(const FloorVariant& v) {
    return v.sized_lights && v.method != Method::paper && !(v.sphere_table > 0);
}

void steps_define(const FloorVariant& v, std::ostringstream& defines) {
    if (v.sphere_steps > 0 && v.method != Method::paper)
        defines << "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS " << v.sphere_steps << "\n";
}

void floor_terms(TermsContext& c) {
    const FloorVariant& v = c.v;
    std::ostringstream& defines = c.text.defines;
    steps_define(v, defines);
    defines << "#define SREFL_HOST_SPHERE_COUNT " << v.spheres << "\n";
    // Filtered edges: the paper's model has the tangency disc's hard edge, which takes the disc's
    // filter (at the light's center); the exact field falls to 0 at its edge and needs none
    // (docs/physics.md, "Filtered edges").
    if (c.paper && c.filtered) {
        defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) srefl_sphere_irradiance_paper_filtered(F, "
                   "srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, 0.0, " << kSphere << "\n";
        c.text.file("lib/sphere_irradiance_paper_filtered.glsl");
    } else if (v.sphere_table > 0 && !c.paper) {
        // The exact field, tabulated per light x sphere by the exact solver (sphere_tables.hpp),
        // read with one bilinear fetch (docs/physics.md "The sphere in one fetch").
        defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) srefl_floor_sphere_table(F, light, k)\n"
                << "#define SREFL_HOST_UNIT_SPHERE_TABLES " << kUnitSphereTables << "\n"
                << "#define SREFL_HOST_SAMPLER_2D_ARRAY(u) " << sampler_declaration(c.target, "sampler2DArray") << "\n";
        c.text.file("floor/sphere_tables.glsl");
    } else if (sized_exact(v)) {
        // A light with a size: the exact integral over the mirror's normals (docs/physics.md
        // "Lights with a size"); a light of radius 0 among them gets the point formula from it.
        defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) srefl_sphere_irradiance_exact_sized(F, "
                   "vec3(0.0, 1.0, 0.0), L, I, srefl_light_size[light].x, " << kSphere << "\n";
        c.text.file("lib/sphere_irradiance_exact_sized.glsl");
    } else {
        // Paper, a light with a size: the point formula at its center.
        defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) "
                << (c.paper ? "srefl_sphere_irradiance_paper" : "srefl_sphere_irradiance_exact") << "(F, L, I, " << kSphere
                << "\n";
        c.text.file(c.paper ? "lib/sphere_irradiance_paper.glsl" : "lib/sphere_irradiance_exact.glsl");
    }
}

// Under the paper's method with a light of a size, its tangency disc's sized form; under the
// exact one the integral over the mirror's normals (the reference's forms).
void probe_terms(TermsContext& c) {
    const bool sized_paper = c.v.sized_lights && c.paper, sized = c.v.sized_lights && !c.paper;
    steps_define(c.v, c.text.defines);
    c.text.defines << "#define SREFL_HOST_SPHERE_COUNT " << c.v.spheres << "\n"
                   << "#define SREFL_HOST_PROBE_SPHERE_TERM(F, N, L, I, light, k) "
                   << (sized_paper ? "srefl_sphere_irradiance_paper_sized(F, N, L, I, srefl_light_size[light].x, "
                       : sized     ? "srefl_sphere_irradiance_exact_sized(F, N, L, I, srefl_light_size[light].x, "
                       : c.paper   ? "srefl_sphere_irradiance_paper_at(F, N, L, I, "
                                   : "srefl_sphere_irradiance_exact_at(F, N, L, I, ")
                   << kSphere << "\n";
    c.text.file(sized_paper ? "lib/sphere_irradiance_paper_sized.glsl"
                : sized     ? "lib/sphere_irradiance_exact_sized.glsl"
                : c.paper   ? "lib/sphere_irradiance_paper_at.glsl"
                            : "lib/sphere_irradiance_exact_at.glsl");
    c.text.file("floor/sphere_blocks.glsl");
}

}  // namespace

const MirrorKind kSpheres = {
    "spheres", "SPHERE", "sphere", &FloorVariant::spheres, 1,
    "srefl_sphere_reflection_point(F, L, srefl_sphere_center[k].xyz, srefl_sphere_center[k].w)",
    {"lib/sphere_reflection_point.glsl", nullptr},
    "floor/fresnel_sphere.glsl", "srefl_floor_fresnel_sphere(%, F, L, srefl_sphere_center[k].xyz, srefl_sphere_center[k].w",
    "srefl_sphere_center[k].xyz, srefl_sphere_center[k].w", "(F, L, light, k)",
    sized_exact, true, true, nullptr, floor_terms, probe_terms,
};

}  // namespace srefl::compose

namespace srefl {

// The spheres' tables are filled by a pass of their own (shader_compose.hpp).
std::string compose_sphere_table_fill_shader(const FloorVariant& v) {
    compose::ShaderText text;
    text.defines << "#define SREFL_HOST_LIGHT_COUNT " << v.lights << "\n"
                 << "#define SREFL_HOST_SPHERE_COUNT " << v.spheres << "\n"
                 << "#define SREFL_HOST_SPHERE_TABLE_SIZE " << v.sphere_table << "\n"
                 << "#define SREFL_HOST_OBJECT_TERMS(F, L, I, light) vec3(0.0)\n";
    if (v.sphere_steps > 0) text.defines << "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS " << v.sphere_steps << "\n";
    // A light with a size: the table holds the integral over the mirror's normals, so the floor's
    // fetch pays for none of it.
    text.defines << "#define SREFL_HOST_SPHERE_TABLE_TERM(F, light, k) "
                 << (v.sized_lights ? "srefl_sphere_irradiance_exact_sized(F, vec3(0.0, 1.0, 0.0), srefl_light[light].xyz, "
                                      "srefl_light[light].w, srefl_light_size[light].x, "
                                    : "srefl_sphere_irradiance_exact(F, srefl_light[light].xyz, srefl_light[light].w, ")
                 << compose::kSphere << "\n";
    if (v.sized_lights) text.file("floor/light_sizes.glsl");
    text.file(v.sized_lights ? "lib/sphere_irradiance_exact_sized.glsl" : "lib/sphere_irradiance_exact.glsl");
    text.file("floor/reflected.glsl");
    text.file("floor/sphere_table_fill.frag.glsl");
    return compose::finished(Target::gl330, text);
}

}  // namespace srefl
