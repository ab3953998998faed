// Per-scene composition of the project's shaders from the drop-in library (glsl/): the host
// writes the prologue (#version, precision, target macros) and compiles in only the object kinds
// and the method a scene uses (issue 6; Filament's and Magnum's way).
#pragma once
#include "draw/floor_variant.hpp"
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
