// Per-scene composition of the project's shaders from the drop-in library (glsl/): the host
// writes the prologue (#version, precision, target macros) and compiles in only the object kinds
// and the method a scene uses (issue 6; Filament's and Magnum's way).
#pragma once
#include "method.hpp"

#include <array>
#include <optional>
#include <string>

namespace srefl {

enum class Target { gl330, es300, vk450 };
std::optional<Target> parse_target(const std::string& s);
const char* to_string(Target t);

// The split of a long pixel footprint (FloorVariant::footprint_strips, docs/physics.md "Filtered
// edges"): strips where the footprint is longer than kFootprintStripAspect times its width, at
// most kFootprintMaxStrips. Chosen on the camera view's grazing cases (tests/gl/test_filtered_edge.cpp):
// aspect 3 and 8 strips reach at 3 degrees what aspect 1 and 16 do (1.0 % at the edge).
constexpr double kFootprintStripAspect = 3.0;
constexpr int kFootprintMaxStrips = 8;

// What a floor shader is compiled for: the key of its cache.
struct FloorVariant {
    Method method = Method::exact;  // paper or exact (splat has its own passes)
    int lights = 1;                 // >= 1
    int circles = 0;                // objects of each kind drawn (after culling)
    int spheres = 0;
    // How many of the circles (sorted first) are horizontal (SREFL_HOST_HORIZONTAL_CIRCLE_COUNT,
    // DrawList::horizontal_circles): those are evaluated by their precomputed characteristic
    // points (glsl/floor/circle_patches.glsl), the rest by the exact inverse test; under both
    // methods, as the closed form is exact for horizontal circles.
    int horizontal_circles = 0;
    int polygons = 0;   // flat convex polygons (glsl/floor/polygons.glsl)
    // The polygons by their characteristic points where bounded (DrawList::polygon_patches:
    // --method paper), the exact test otherwise; false: the exact test for all.
    bool polygon_patches = false;
    int cylinders = 0;  // cylinders' side surfaces, exact under both methods (glsl/floor/cylinders.glsl)
    int cones = 0;      // cones' side surfaces, exact under both methods (glsl/floor/cones.glsl)
    // Sub-samples per pixel side of the map pass: ref::kBaseSubsamples with edge refinement (the
    // floor command's pixel means), or 1: one evaluation at the pixel's center, no refinement
    // (what a real-time floor pass pays per fragment).
    int subsamples = 4;
    // Adds the lights' direct irradiance I cos/d^2 to the map: the floor pass an app draws anyway,
    // as the baseline the reflection's cost is measured against (srefl bench), not the contract's map.
    bool direct_light = false;
    // The exact sphere's Halley steps (SREFL_SPHERE_IRRADIANCE_EXACT_STEPS); 0: the library's
    // default (2). srefl bench measures 1 and 3 beside it: the solver's error against its time.
    int sphere_steps = 0;
    // Some light has a radius > 0: discs take srefl_circle_irradiance_sized (under either
    // method) with the light's radius from SreflLightSizes; spheres keep the point formula at the
    // light's center (their closed form, host/reference/sized_light.hpp). false: none of the size code.
    bool sized_lights = false;
    // The camera view's floor (FloorStage::view_fragment) shadows the lights' direct light: per
    // light, the visibility of the light from F through every object drawn (a point light: the
    // segment tests F -> L, glsl/lib/segment_meets_*.glsl; a light with a size: the soft-shadow
    // closed forms glsl/lib/*_light_visibility.glsl, cylinders hard from the light's center).
    // Set by the view pass where some object may shadow the visible floor (draw/shadow_pairs.hpp);
    // false: none of the shadow code. No part in the map and probe stages.
    bool direct_shadows = false;
    // Some drawn cylinder mirrors on its inner face (docs/physics.md "Concave faces"):
    // srefl_cylinder_inner_paths per cylinder whose side says so (SreflCylinders' side), and the
    // number of lit paths in the edge test (the caustic's folds). self_occlusion: their own walls
    // block their paths (the scene's occlusion, the exact method). false: none of that code.
    bool concave_cylinders = false;
    bool self_occlusion = false;
    // The exact spheres tabulated: the side n of each light x sphere's table (host/gl/sphere_tables.hpp,
    // glsl/floor/sphere_tables.glsl), one fetch a fragment instead of the solve; 0: the solve (the
    // default, and what every map takes). Ignored under the paper's method.
    int sphere_table = 0;
    // The flat mirrors' patch edges (discs, polygons, the paper's sphere) filtered over the pixel's
    // footprint on the floor, in quadrature with the light's own trace (docs/physics.md, "Filtered
    // edges"): the real-time passes' form, where one evaluation a pixel would draw a staircase. Takes
    // effect in the camera view and in the map pass of subsamples 1 (the grid cell as footprint);
    // the floor command's refined means need none. false: none of its code. Every disc then takes
    // srefl_circle_irradiance_filtered (horizontal ones too: their closed form has no edge to blur).
    bool filtered_edges = false;
    // With filtered_edges, in the camera view: a pixel's footprint longer than
    // kFootprintStripAspect times its width is split into strips (at most kFootprintMaxStrips),
    // each filtered (glsl/floor/pixel_footprint.glsl). Set by the view pass where some pixel of
    // the visible floor has such a footprint (view_footprint_aspect); false: one evaluation a
    // pixel, none of the split's code (a map's square cells, a view from above).
    bool footprint_strips = false;
    // The camera view's shading samples per pixel (srefl render --samples N): the reflected term at
    // N points of the pixel's parallelogram on the floor, each filtered over its share when
    // filtered_edges. >= 1; the map pass ignores it.
    int view_samples = 1;
    // Objects that block each other (docs/physics.md "Occlusion", glsl/floor/occlusion.glsl; the
    // draw list's OcclusionTable): the terms per light of SreflOcclusion's masks, 0 for none (then
    // no occlusion code at all); per blocker kind (circles, spheres, polygons, cylinders) how
    // many blockers the block holds (0: that kind's segment test is not compiled); per mirror
    // kind whether its terms' paths are tested (false: its loop keeps today's code).
    int occlusion_mirrors = 0;
    std::array<int, 4> blockers{};
    std::array<bool, 4> tested{};
    // Fresnel (docs/physics.md "Fresnel", glsl/floor/fresnel.glsl): per mirror kind (circles,
    // spheres, polygons, cylinders) whether some drawn object of it has Fresnel (its hook scales
    // its terms), and which formulas the scene uses; all false: none of the Fresnel code.
    std::array<bool, 4> fresnel{};
    bool fresnel_schlick = false;
    bool fresnel_complex = false;
    bool operator<(const FloorVariant& o) const;
};

// Which shader stage, and which main: the floor map pass (fragment, full-screen vertex), or the
// camera view's floor (glsl/view/floor.*.glsl: world position in, direct light + reflection out).
// footprint_vertex: one term's footprint polygon (glsl/floor/footprint.vert.glsl, issue 15), the
// vertex stage of both passes' footprint draws; only a pass that draws a bounded term over its
// footprint compiles it.
// view_irradiance_fragment: the camera view's floor irradiance, linear, into a float target the
// footprint draws add to (glsl/view/floor_irradiance.frag.glsl).
// map_chunk_fragment: the map pass's form for a driver that caps a fragment's loop iterations
// (host/gl/loop_budget.hpp): the same sums drawn in runs, and the census of what one evaluation
// of the terms spends.
// view_trace_fragment: the camera view's rays (glsl/view/trace.frag.glsl, with fullscreen_vertex):
// the mirrors, the light spheres and the floor they show, drawn over the floor pass; its variant
// has every object (the rays meet any of them) and direct_shadows where there are objects.
enum class FloorStage {
    map_fragment, fullscreen_vertex, view_fragment, view_vertex, footprint_vertex, view_irradiance_fragment,
    map_chunk_fragment, view_trace_fragment
};

// The define of the discs' bound test (glsl/floor/circle_band.glsl) as composed, "(near)": a
// cost measurement replaces its body by (true) or (false) to force one path (bench/aco_paths.hpp).
extern const char* const kCircleBand;
// The polygons' (glsl/floor/polygon_band.glsl), "#define SREFL_HOST_POLYGON_BAND(near) (near)".
extern const char* const kPolygonBand;

// The complete shader source for the target, #version line first.
std::string compose_floor_shader(const FloorVariant& variant, FloorStage stage, Target target);

// The probe pass's fragment shader (glsl/floor/probe.frag.glsl, `srefl probe`): E at receivers of
// any orientation, the variant's kinds and method compiled in (its subsamples, direct_light and
// horizontal_circles play no part: every disc takes the inverse test). probe_unit: the receivers'
// texture unit (SREFL_HOST_UNIT_PROBE_RECEIVERS). Its vertex shader is FloorStage::fullscreen_vertex's.
std::string compose_probe_shader(const FloorVariant& variant, Target target, int probe_unit);

// The fragment shader that fills the variant's sphere tables (glsl/floor/sphere_table_fill.frag.glsl),
// one layer a draw, with FloorStage::fullscreen_vertex's vertex shader; GL 3.3 (the host's pass).
std::string compose_sphere_table_fill_shader(const FloorVariant& variant);

// The prologue alone (#version, precision, target macros) followed by the given library text
// with its #include lines resolved; for the project's other passes and for tests.
std::string compose_shader(const std::string& defines, const std::string& glsl_file, Target target);

// The brute force's compute shaders (glsl/splat/*.comp.glsl) have their own targets: GLSL 4.30
// core (GL 4.3+, what SplatPass compiles) and Vulkan GLSL 450. GLSL ES 3.00 (WebGL 2) has no
// compute shaders, and GLSL 3.30 neither.
enum class ComputeTarget { gl430, vk450 };
const char* to_string(ComputeTarget t);
// The complete compute shader: #version, the local size, the splat bindings, the photon's origin
// (SREFL_HOST_PHOTON_ORIGIN: the light's center, or with sized_light a point of its surface), the
// file resolved.
std::string compose_compute_shader(const std::string& glsl_file, int local_size, ComputeTarget target,
                                   bool sized_light = false);

// The text of a file of glsl/ with its `#include "x.glsl"` lines replaced by the files (each
// file once: the library's include guards would drop the repeats anyway). Each file's text
// starts with `#line 1 K // FILE` and the including file resumes with `#line N K'`: K is the
// file's source-string number, glsl_file_number (docs/interface.md "Line numbers"); the host's
// own text (prologue, defines) is string 0.
std::string resolve_includes(const std::string& glsl_file);

// The source-string number of a file of glsl/ in #line directives: its position, from 1, in the
// sorted list of embedded files (glsl_sources()). Throws std::logic_error for a file not embedded.
int glsl_file_number(const std::string& glsl_file);
// The file of a number, nullopt for none (0: the host's text).
std::optional<std::string> glsl_file_of_number(int number);

// A compiler's log with each leading "K:N" (Mesa, glslang "ERROR: K:N") or "K(N)" (NVIDIA)
// written as "glsl/FILE:N".
std::string name_glsl_lines(const std::string& log);

}  // namespace srefl
