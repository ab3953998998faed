#include "compose/shader_compose.hpp"

#include "compose/glsl_sources.hpp"
#include "reference/floor_map.hpp"
#include "shader_interface.hpp"

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace srefl {
namespace {

const std::string& source(const std::string& file) {
    const auto& all = glsl_sources();
    auto it = all.find(file);
    if (it == all.end()) throw std::logic_error("no GLSL file " + file + " embedded");
    return it->second;
}

// Appends the file with its includes resolved, each under a `#line N K // file` directive so a
// compiler's log names the file and line (GLSL's #line takes a source-string number, not a
// name: K is glsl_file_number(file), and name_glsl_lines maps "K:N" back to the file).
void append_resolved(const std::string& file, std::set<std::string>& seen, std::string& out) {
    if (!seen.insert(file).second) return;
    const std::string number = std::to_string(glsl_file_number(file));
    out += "#line 1 " + number + " // " + file + "\n";
    std::istringstream lines(source(file));
    std::string line;
    int line_number = 0;
    while (std::getline(lines, line)) {
        ++line_number;
        const std::string directive = "#include \"";
        if (line.rfind(directive, 0) == 0) {
            const std::string included =
                line.substr(directive.size(), line.find('"', directive.size()) - directive.size());
            if (seen.count(included)) {  // already in: an empty line keeps the numbering
                out += "\n";
                continue;
            }
            append_resolved(included, seen, out);
            // Since GLSL 3.30 / ES 3.00, #line N numbers the line after it N.
            out += "#line " + std::to_string(line_number + 1) + " " + number + "\n";
        } else {
            out += line + "\n";
        }
    }
}

// The bindings of shader_interface.hpp, the one place they are written: those the text uses
// (a scene's shader holds no name of a kind it does not draw).
std::string binding_defines(const std::string& text) {
    std::string out;
    for (const BlockBinding& b : block_bindings())
        if (text.find(b.define) != std::string::npos)
            out += std::string("#define ") + b.define + " " + std::to_string(b.binding) + "\n";
    return out;
}

std::string target_prologue(Target target) {
    switch (target) {
        case Target::gl330:
            return "#version 330 core\n"
                   "#define SREFL_HOST_UNIFORM_BLOCK(b) layout(std140) uniform\n"
                   "#define SREFL_HOST_VERTEX_ID gl_VertexID\n"
                   "#define SREFL_HOST_IN(l) in\n"
                   "#define SREFL_HOST_OUT(l) out\n";
        case Target::es300:
            return "#version 300 es\n"
                   "precision highp float;\n"
                   "precision highp int;\n"
                   "#define SREFL_HOST_UNIFORM_BLOCK(b) layout(std140) uniform\n"
                   "#define SREFL_HOST_VERTEX_ID gl_VertexID\n"
                   "#define SREFL_HOST_IN(l) in\n"
                   "#define SREFL_HOST_OUT(l) out\n";
        case Target::vk450:
            return "#version 450\n"
                   "#define SREFL_HOST_UNIFORM_BLOCK(b) layout(std140, binding = b) uniform\n"
                   "#define SREFL_HOST_VERTEX_ID gl_VertexIndex\n"
                   "#define SREFL_HOST_IN(l) layout(location = l) in\n"
                   "#define SREFL_HOST_OUT(l) layout(location = l) out\n";
    }
    return "";
}

// The prologue of a shader whose text after it is `text`.
std::string prologue(Target target, const std::string& text) { return target_prologue(target) + binding_defines(text); }

// The declaration of a highp sampler of `type` on unit / binding u (a macro's body: u is its parameter).
std::string sampler_declaration(Target target, const std::string& type) {
    return target == Target::vk450 ? "layout(binding = u) uniform " + type
                                   : target == Target::es300 ? "uniform highp " + type : "uniform " + type;
}

}  // namespace

const char* const kCircleBand = "#define SREFL_HOST_CIRCLE_BAND(near) (near)\n";
const char* const kPolygonBand = "#define SREFL_HOST_POLYGON_BAND(near) (near)\n";

namespace {

// SREFL_HOST_SPHERE_TERM(F, L, I, light, k): the method's function on sphere k.
std::string sphere_term_define(bool paper) {
    return std::string("#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) ") +
           (paper ? "srefl_sphere_irradiance_paper" : "srefl_sphere_irradiance_exact") +
           "(F, L, I, srefl_sphere_center[k].xyz, srefl_sphere_center[k].w, srefl_sphere_material[k].x)\n";
}

// SREFL_HOST_<name>(F, N, L, I, light, k): cylinder k's sized form at the receiver (F, normal N);
// defined only where a light has a size, so a point light's source keeps its exact form's call.
std::string cylinder_sized_term_define(const char* name, const char* normal) {
    return std::string("#define SREFL_HOST_") + name + "(F, N, L, I, light, k) srefl_cylinder_irradiance_sized(F, " +
           normal + ", L, I, srefl_light_size[light].x, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz, "
                    "srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w, srefl_cylinder_material[k].x)\n";
}

}  // namespace

int glsl_file_number(const std::string& file) {
    const auto& all = glsl_sources();
    auto it = all.find(file);
    if (it == all.end()) throw std::logic_error("no GLSL file " + file + " embedded");
    return 1 + int(std::distance(all.begin(), it));
}

std::optional<std::string> glsl_file_of_number(int number) {
    const auto& all = glsl_sources();
    if (number < 1 || number > int(all.size())) return std::nullopt;
    return std::next(all.begin(), number - 1)->first;
}

namespace {

// "K:N" or "K(N)" at `at` (digits, a ':' or '(', digits): the file of K and its position.
bool read_location(const std::string& s, size_t at, size_t& end, int& number, std::string& line) {
    size_t i = at;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    if (i == at || i - at > 6 || i >= s.size() || (s[i] != ':' && s[i] != '(')) return false;
    size_t j = i + 1;
    while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
    if (j == i + 1) return false;
    number = std::stoi(s.substr(at, i - at));
    line = s.substr(i + 1, j - i - 1);
    end = j + (s[i] == '(' && j < s.size() && s[j] == ')' ? 1 : 0);
    return true;
}

}  // namespace

std::string name_glsl_lines(const std::string& log) {
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        // Mesa "K:N(C): error", NVIDIA "K(N) : error", glslang "ERROR: K:N: ...".
        size_t at = 0;
        for (const char* prefix : {"ERROR: ", "WARNING: "})
            if (line.rfind(prefix, 0) == 0) at = std::string(prefix).size();
        size_t end = 0;
        int number = 0;
        std::string row;
        if (read_location(line, at, end, number, row)) {
            if (auto file = glsl_file_of_number(number)) line = line.substr(0, at) + "glsl/" + *file + ":" + row + line.substr(end);
        }
        out += line + "\n";
    }
    return out;
}

std::optional<Target> parse_target(const std::string& s) {
    if (s == "gl330") return Target::gl330;
    if (s == "es300") return Target::es300;
    if (s == "vk450") return Target::vk450;
    return std::nullopt;
}

const char* to_string(Target t) { return t == Target::gl330 ? "gl330" : t == Target::es300 ? "es300" : "vk450"; }

const char* to_string(ComputeTarget t) { return t == ComputeTarget::gl430 ? "gl430" : "vk450"; }

std::string compose_compute_shader(const std::string& glsl_file, int local_size, ComputeTarget target, bool sized_light) {
    // Where a photon leaves from (splat/photons.comp.glsl): a point light's center; a light with a
    // size, a point of its surface from two more uniforms, the hash of the photon's hash h
    // (independent of the direction's bits), by splat/sized_light_origin.glsl.
    const std::string origin =
        sized_light ? resolve_includes("splat/sized_light_origin.glsl") +
                          "#define SREFL_HOST_PHOTON_ORIGIN(h, d) srefl_sized_light_origin(vec2(srefl_pcg3d(h).xy >> 8u) * "
                          "(1.0 / 16777216.0), srefl_splat_light.xyz, srefl_splat_light.w, d)\n"
                    : std::string("#define SREFL_HOST_PHOTON_ORIGIN(h, d) srefl_splat_light.xyz\n");
    return std::string(target == ComputeTarget::gl430 ? "#version 430 core\n" : "#version 450\n") +
           "#define SREFL_SPLAT_LOCAL_SIZE " + std::to_string(local_size) + "\n" + splat_binding_defines() + origin +
           resolve_includes(glsl_file);
}

std::string resolve_includes(const std::string& glsl_file) {
    std::set<std::string> seen;
    std::string out;
    append_resolved(glsl_file, seen, out);
    return out;
}

std::string compose_shader(const std::string& defines, const std::string& glsl_file, Target target) {
    const std::string text = defines + resolve_includes(glsl_file);
    return prologue(target, text) + text;
}

namespace {

// The camera view's shadows of the direct light (FloorVariant::direct_shadows): per kind drawn, its
// visibility product (glsl/view/shadow_*.glsl) with the term the lights need: the segment test
// F -> L (a point), or the soft-shadow closed form where the light has a size (cylinders and
// cones: hard from the light's center, no closed form). SREFL_HOST_DIRECT_VISIBILITY(F, L, light) multiplies them.
void append_direct_shadows(const FloorVariant& v, std::ostringstream& defines, std::set<std::string>& seen,
                           std::string& body) {
    const bool sized = v.sized_lights;
    if (sized) append_resolved("floor/light_sizes.glsl", seen, body);
    auto soft = [&](const std::string& closed, const std::string& hard) {
        return sized ? "(srefl_light_size[light].x > 0.0 ? " + closed + " : (" + hard + " ? 0.0 : 1.0))"
                     : "(" + hard + " ? 0.0 : 1.0)";
    };
    std::string product;
    auto add = [&](const std::string& f) { product += (product.empty() ? "" : " * ") + f; };
    if (v.circles > 0) {
        const std::string disc = "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w";
        defines << "#define SREFL_HOST_CIRCLE_SHADOW(F, L, light, k) "
                << soft("srefl_disc_light_visibility(F, L, srefl_light_size[light].x, " + disc + ")",
                        "srefl_segment_meets_disc(F, L, " + disc + ")")
                << "\n";
        append_resolved("lib/segment_meets_disc.glsl", seen, body);
        if (sized) append_resolved("lib/disc_light_visibility.glsl", seen, body);
        append_resolved("view/shadow_circles.glsl", seen, body);
        add("srefl_view_circles_visibility(F, L, light)");
    }
    if (v.spheres > 0) {
        const std::string ball = "srefl_sphere_center[k].xyz, srefl_sphere_center[k].w";
        defines << "#define SREFL_HOST_SPHERE_SHADOW(F, L, light, k) "
                << soft("srefl_sphere_light_visibility(F, L, srefl_light_size[light].x, " + ball + ")",
                        "srefl_segment_meets_sphere(F, L, " + ball + ")")
                << "\n";
        append_resolved("lib/segment_meets_sphere.glsl", seen, body);
        if (sized) append_resolved("lib/sphere_light_visibility.glsl", seen, body);
        append_resolved("view/shadow_spheres.glsl", seen, body);
        add("srefl_view_spheres_visibility(F, L, light)");
    }
    if (v.polygons > 0) {
        const std::string plate = "srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V, int(srefl_polygon_plane[k].w)";
        defines << "#define SREFL_HOST_POLYGON_SHADOW(F, L, light, V, k) "
                << soft("srefl_polygon_light_visibility(F, L, srefl_light_size[light].x, " + plate + ")",
                        "srefl_segment_meets_polygon(F, L, " + plate + ")")
                << "\n";
        append_resolved("lib/segment_meets_polygon.glsl", seen, body);
        if (sized) append_resolved("lib/polygon_light_visibility.glsl", seen, body);
        append_resolved("view/shadow_polygons.glsl", seen, body);
        add("srefl_view_polygons_visibility(F, L, light)");
    }
    if (v.cylinders > 0) {
        append_resolved("lib/segment_meets_cylinder.glsl", seen, body);
        append_resolved("view/shadow_cylinders.glsl", seen, body);
        add("srefl_view_cylinders_visibility(F, L)");
    }
    if (v.cones > 0) {
        append_resolved("lib/segment_meets_cone.glsl", seen, body);
        append_resolved("view/shadow_cones.glsl", seen, body);
        add("srefl_view_cones_visibility(F, L)");
    }
    defines << "#define SREFL_HOST_DIRECT_VISIBILITY(F, L, light) (" << (product.empty() ? "1.0" : product) << ")\n";
}

// Where a kind's objects start in SreflFresnel (draw_list's fresnel_offsets, from the variant's
// counts: each kind with Fresnel in turn, every object of it); -1 for a kind without Fresnel.
int fresnel_start(const FloorVariant& v, int kind) {
    if (!v.fresnel[size_t(kind)]) return -1;
    const int counts[4] = {v.circles, v.spheres, v.polygons, v.cylinders};
    int at = 0;
    for (int k = 0; k < kind; ++k) at += v.fresnel[size_t(k)] ? counts[k] : 0;
    return at;
}

// The camera view's rays (FloorStage::view_trace_fragment): each kind's intersection (glsl/view/trace_*.glsl)
// and, where some light has a radius, the light spheres'; SREFL_HOST_TRACE_OBJECTS calls them.
void append_trace_kinds(const FloorVariant& v, std::ostringstream& defines, std::set<std::string>& seen,
                        std::string& body) {
    append_resolved("view/trace_hit.glsl", seen, body);
    std::string calls;
    const std::pair<int, const char*> kinds[5] = {{v.circles, "circles"},
                                                  {v.spheres, "spheres"},
                                                  {v.polygons, "polygons"},
                                                  {v.cylinders, "cylinders"},
                                                  {v.cones, "cones"}};
    for (const auto& [count, name] : kinds) {
        if (count == 0) continue;
        append_resolved(std::string("view/trace_") + name + ".glsl", seen, body);
        calls += std::string(" srefl_trace_") + name + "(o, d, skip, t0, h);";
    }
    if (v.sized_lights) {
        append_resolved("floor/light_sizes.glsl", seen, body);
        append_resolved("view/trace_lights.glsl", seen, body);
        calls += " srefl_trace_lights(o, d, t0, h);";
    }
    if (!v.direct_shadows) defines << "#define SREFL_HOST_DIRECT_VISIBILITY(F, L, light) 1.0\n";
    defines << "#define SREFL_HOST_TRACE_OBJECTS(o, d, skip, t0, h)" << calls << "\n";
    // Fresnel's factor at a mirror the ray meets, where some kind has it.
    std::string at;
    for (int kind = 0; kind < 4; ++kind) at += std::string(kind ? ", " : "") + std::to_string(fresnel_start(v, kind));
    if (std::find(v.fresnel.begin(), v.fresnel.end(), true) == v.fresnel.end()) {
        defines << "#define SREFL_HOST_TRACE_FRESNEL(id, c) 1.0\n";
    } else {
        defines << "#define SREFL_HOST_TRACE_FRESNEL_AT ivec4(" << at << ")\n"
                << "#define SREFL_HOST_TRACE_FRESNEL(id, c) srefl_trace_fresnel(id, c)\n";
        append_resolved("view/trace_fresnel.glsl", seen, body);
    }
}

// Objects that block each other (docs/physics.md "Occlusion"): a variant with occlusion_mirrors
// > 0 tests each lit term's path L -> S -> F against its blockers (SreflOcclusion's mask of the
// term). Only the mirror kinds whose terms have blockers find S, and only the blocker kinds in
// some mask are tested; a variant without blocking gets none of it, and each kind's loop keeps
// its term unchanged (the hook macro is the term itself).
bool occludes(const FloorVariant& v) { return v.occlusion_mirrors > 0; }

// A mirror kind's hook: `e` kept, or dropped where the path through S is blocked. S is found only
// where the term is lit (the ternary: a GPU skips the solve there).
// Fresnel (glsl/floor/fresnel.glsl): where the kind has an object with Fresnel, the hook's term
// scaled by F(theta) at its reflection point; `term` the term as it reaches F.
std::string fresnel_wrapped(const FloorVariant& v, int kind, const char* name, const std::string& term) {
    if (!v.fresnel[size_t(kind)]) return term;
    const std::string i = std::to_string(fresnel_start(v, kind)) + " + (k)";
    const std::string n = name;
    if (n == "CIRCLE_PATCH") return "srefl_floor_fresnel_virtual(" + term + ", F, Lv, vec3(0.0, 1.0, 0.0), " + i + ")";
    if (n == "CIRCLE")
        return "srefl_floor_fresnel_flat(" + term + ", F, L, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, " + i + ")";
    if (n == "POLYGON")
        return "srefl_floor_fresnel_flat(" + term + ", F, L, srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, " + i + ")";
    if (n == "SPHERE")
        return "srefl_floor_fresnel_sphere(" + term + ", F, L, srefl_sphere_center[k].xyz, srefl_sphere_center[k].w, " + i + ")";
    return "srefl_floor_fresnel_cylinder(" + term + ", F, L, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz, "
           "srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w, " + i + ")";
}

std::string unblocked_hook(const FloorVariant& v, int kind, const char* name, const std::string& point,
                           const char* parameters = "(F, L, light, k, e)") {
    const std::string head = std::string("#define SREFL_HOST_") + name + "_UNBLOCKED" + parameters + " ";
    if (!occludes(v) || !v.tested[size_t(kind)]) return head + fresnel_wrapped(v, kind, name, "(e)") + "\n";
    const int offsets[4] = {0, v.circles, v.circles + v.spheres, v.circles + v.spheres + v.polygons};
    return head + fresnel_wrapped(v, kind, name,
                                  "srefl_floor_unblocked(e, L, (e) > 0.0 ? " + point + " : vec4(0.0), F, (light) * " +
                                      std::to_string(v.occlusion_mirrors) + " + " + std::to_string(offsets[kind]) +
                                      " + (k))") +
           "\n";
}

// Fresnel's block, formulas and factors (glsl/floor/fresnel.glsl), before the kinds' files; none
// where no drawn object has Fresnel.
void append_fresnel_head(const FloorVariant& v, std::ostringstream& defines, std::set<std::string>& seen,
                         std::string& body) {
    const std::array<bool, 4>& f = v.fresnel;
    if (!(f[0] || f[1] || f[2] || f[3])) return;
    const int counts[4] = {v.circles, v.spheres, v.polygons, v.cylinders};
    int count = 0;
    for (int k = 0; k < 4; ++k) count += f[size_t(k)] ? counts[k] : 0;
    const std::string schlick = "srefl_fresnel_schlick(f.y, c)", complex = "srefl_fresnel_complex(f.y, f.z, c)";
    defines << "#define SREFL_HOST_FRESNEL_COUNT " << std::max(count, 1) << "\n"
            << "#define SREFL_HOST_FRESNEL(f, c) "
            << (v.fresnel_schlick && v.fresnel_complex ? "((f).x == 1.0 ? " + schlick + " : (f).x == 2.0 ? " + complex + " : 1.0)"
                : v.fresnel_schlick                  ? "((f).x == 1.0 ? " + schlick + " : 1.0)"
                                                     : "((f).x == 2.0 ? " + complex + " : 1.0)")
            << "\n";
    if (v.fresnel_schlick) append_resolved("lib/fresnel_schlick.glsl", seen, body);
    if (v.fresnel_complex) append_resolved("lib/fresnel_complex.glsl", seen, body);
    append_resolved("floor/fresnel.glsl", seen, body);
    if (f[0] || f[2]) append_resolved("floor/fresnel_flat.glsl", seen, body);
    if (f[1]) append_resolved("floor/fresnel_sphere.glsl", seen, body);
    if (f[3]) append_resolved("floor/fresnel_cylinder.glsl", seen, body);
}

// The defines of the hooks of every kind present (the kinds' loops name them).
void write_unblocked_hooks(const FloorVariant& v, std::ostringstream& defines) {
    if (v.circles > 0) {
        defines << unblocked_hook(v, 0, "CIRCLE",
                                  "srefl_mirror_reflection_point(F, L, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz)");
        // Horizontal discs by their characteristic points: the plane is the one L and L' mirror
        // each other in (its block is declared after them).
        defines << unblocked_hook(v, 0, "CIRCLE_PATCH", "srefl_floor_patch_reflection_point(F, L, Lv)", "(F, L, Lv, light, k, e)");
    }
    if (v.spheres > 0)
        defines << unblocked_hook(v, 1, "SPHERE",
                                  "srefl_sphere_reflection_point(F, L, srefl_sphere_center[k].xyz, srefl_sphere_center[k].w)");
    if (v.polygons > 0)
        defines << unblocked_hook(v, 2, "POLYGON",
                                  "srefl_mirror_reflection_point(F, L, srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz)");
    if (v.cylinders > 0)
        defines << unblocked_hook(v, 3, "CYLINDER",
                                  "srefl_cylinder_reflection_point(F, L, srefl_cylinder_center[k].xyz, srefl_cylinder_axis[k].xyz, "
                                  "srefl_cylinder_center[k].w, srefl_cylinder_axis[k].w)");
    if (v.concave_cylinders)  // each inner path's own S (floor/cylinders.glsl)
        defines << unblocked_hook(v, 3, "CYLINDER_PATH", "vec4(S, 1.0)", "(F, L, light, k, e, S)");
}

// Cylinders with a concave face (docs/physics.md "Concave faces"): the inner paths' solver, and
// whether their own walls block them.
void append_concave_faces(const FloorVariant& v, std::ostringstream& defines, std::set<std::string>& seen,
                          std::string& body) {
    if (!v.concave_cylinders) return;
    defines << "#define SREFL_HOST_CONCAVE_CYLINDERS 1\n"
            << "#define SREFL_HOST_SELF_OCCLUSION " << (v.self_occlusion ? "true" : "false") << "\n";
    append_resolved("lib/cylinder_inner_irradiance.glsl", seen, body);
}

// What goes before the kinds' files: the hook's declaration and the reflection points it finds.
void append_occlusion_head(const FloorVariant& v, std::set<std::string>& seen, std::string& body) {
    if (!occludes(v)) return;
    append_resolved("floor/occlusion_hook.glsl", seen, body);
    if (v.tested[0] || v.tested[2]) append_resolved("lib/mirror_reflection_point.glsl", seen, body);
    if (v.tested[0]) append_resolved("floor/patch_reflection_point.glsl", seen, body);
    if (v.tested[1]) append_resolved("lib/sphere_reflection_point.glsl", seen, body);
    if (v.tested[3]) append_resolved("lib/cylinder_reflection_point.glsl", seen, body);
}

// What goes after them: SreflOcclusion, the blocker kinds' tests, the hook's definition.
void append_occlusion_tail(const FloorVariant& v, std::ostringstream& defines, std::set<std::string>& seen,
                           std::string& body) {
    if (!occludes(v)) return;
    const char* kinds[4] = {"CIRCLE", "SPHERE", "POLYGON", "CYLINDER"};
    const char* files[4] = {"floor/blocking_circles.glsl", "floor/blocking_spheres.glsl", "floor/blocking_polygons.glsl",
                            "floor/blocking_cylinders.glsl"};
    const char* tests[4] = {"srefl_blocked_by_circles(L, Sa, Sb, F, m.x)", "srefl_blocked_by_spheres(L, Sa, Sb, F, m.y)",
                            "srefl_blocked_by_polygons(L, Sa, Sb, F, m.z)", "srefl_blocked_by_cylinders(L, Sa, Sb, F, m.w)"};
    const int vec4s[4] = {2, 1, 18, 2};  // a blocker's vec4s in srefl_blocker
    int at = 0;
    std::string any;
    for (int kind = 0; kind < 4; ++kind) {
        const int n = v.blockers[size_t(kind)];
        if (n == 0) continue;
        defines << "#define SREFL_HOST_BLOCKING_" << kinds[kind] << "_COUNT " << n << "\n"
                << "#define SREFL_HOST_BLOCKING_" << kinds[kind] << "_AT " << at << "\n";
        at += n * vec4s[kind];
        any += (any.empty() ? "" : " || ") + std::string(tests[kind]);
    }
    defines << "#define SREFL_HOST_OCCLUSION_TERMS " << v.lights * v.occlusion_mirrors << "\n"
            << "#define SREFL_HOST_BLOCKER_VEC4S " << std::max(at, 1) << "\n"
            << "#define SREFL_HOST_BLOCKER_TESTS(L, Sa, Sb, F, m) (" << (any.empty() ? "false" : any) << ")\n";
    append_resolved("floor/occlusion_block.glsl", seen, body);
    for (int kind = 0; kind < 4; ++kind)
        if (v.blockers[size_t(kind)] > 0) append_resolved(files[kind], seen, body);
    append_resolved("floor/occlusion.glsl", seen, body);
}

}  // namespace

std::string compose_floor_shader(const FloorVariant& v, FloorStage stage, Target target) {
    if (stage == FloorStage::fullscreen_vertex) return compose_shader("", "floor/fullscreen.vert.glsl", target);
    if (stage == FloorStage::view_vertex) return compose_shader("", "view/floor.vert.glsl", target);
    if (stage == FloorStage::footprint_vertex)
        return compose_shader("#define SREFL_HOST_FOOTPRINT_CORNERS " + std::to_string(kMaxFootprintCorners) + "\n",
                              "floor/footprint.vert.glsl", target);

    // Only the files of the kinds present and of the method chosen go in, so the source holds no
    // code, and no comment, of what the scene does not use.
    const bool paper = v.method == Method::paper;
    std::ostringstream defines;
    defines << "#define SREFL_HOST_LIGHT_COUNT " << v.lights << "\n"
            << "#define SREFL_HOST_BASE_SUBSAMPLES " << (v.subsamples > 1 ? v.subsamples : 1) << "\n"
            << "#define SREFL_HOST_EDGE_SUBSAMPLES " << (v.subsamples > 1 ? ref::kEdgeSubsamples : 1) << "\n";
    std::set<std::string> seen;
    std::string body, terms;
    // The real-time passes' filtered edges: the footprint's globals first, the terms read them.
    const bool view = stage == FloorStage::view_fragment;
    const bool filtered = v.filtered_edges && (view || v.subsamples <= 1);
    const char* rho = v.sized_lights ? "srefl_light_size[light].x" : "0.0";
    if (filtered) {
        const bool strips = view && v.footprint_strips;
        defines << "#define SREFL_HOST_FOOTPRINT_MAX_STRIPS " << (strips ? kFootprintMaxStrips : 1) << "\n";
        if (strips) defines << "#define SREFL_HOST_FOOTPRINT_STRIP_ASPECT " << std::fixed << std::setprecision(3)
                            << kFootprintStripAspect << std::defaultfloat << "\n";
        append_resolved("floor/pixel_footprint.glsl", seen, body);
    }
    // The lights' radii, read by the discs', polygons' and cylinders' sized forms and the exact
    // sphere's integral (the paper's sphere keeps the point formula at the light's center; a
    // tabulated sphere has its table's size built in).
    const bool sized_exact_spheres = v.sized_lights && v.spheres > 0 && !paper && !(v.sphere_table > 0);
    if (v.sized_lights && (v.circles > 0 || v.polygons > 0 || v.cylinders > 0 || sized_exact_spheres))
        append_resolved("floor/light_sizes.glsl", seen, body);
    defines << "#define SREFL_HOST_FLOOR_REFLECTED(F, Fx, Fy, g) "
            << (filtered ? "srefl_floor_reflected_filtered(F, Fx, Fy, g)" : "srefl_floor_reflected(F)") << "\n";
    if (view) defines << "#define SREFL_HOST_VIEW_SAMPLES " << std::max(1, v.view_samples) << "\n";
    write_unblocked_hooks(v, defines);
    append_occlusion_head(v, seen, body);
    append_fresnel_head(v, defines, seen, body);
    if (v.circles > 0) {
        // Horizontal discs (sorted first) are summed by their characteristic points, computed
        // once per light x disc in double on the host: for them the paper's closed form IS the
        // exact lit region (docs/physics.md: the projection from L' is a homothety), one distance test
        // a fragment, and precise where float32 cannot hold the disc and the light (a patch 4e4
        // away). Tilted discs, which have no closed form, take the exact inverse test.
        // A light with a size: every disc (the draw list then counts no horizontal one) takes the
        // sized closed form, the point formula times the fraction of the cone to the virtual
        // sphere that passes the aperture. Filtered edges: every disc takes that fraction with
        // the pixel's footprint added to the trace.
        const int horizontal = (v.sized_lights || filtered) ? 0 : std::clamp(v.horizontal_circles, 0, v.circles);
        defines << "#define SREFL_HOST_CIRCLE_COUNT " << v.circles << "\n"
                << "#define SREFL_HOST_HORIZONTAL_CIRCLE_COUNT " << horizontal << "\n"
                << "#define SREFL_HOST_CIRCLE_PATCH_TERMS(F, L, light) "
                << (horizontal > 0 ? "srefl_floor_circle_patches(F, L, light)" : "vec3(0.0)") << "\n";
        if (horizontal > 0) {
            append_resolved("lib/circle_irradiance_patch.glsl", seen, body);
            append_resolved("floor/circle_patches.glsl", seen, body);
        }
        const char* disc = "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w, "
                           "srefl_circle_normal[k].w)";
        // Both rim forms behind the bound test of floor/circle_band.glsl (SREFL_HOST_CIRCLE_NEAR): a
        // wave away from every rim runs the point formula only (the forms' own fast paths, decided
        // before their cost).
        const char* disc_R = "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w, "
                             "srefl_circle_normal[k].w, e)";
        if (filtered) {
            defines << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) srefl_circle_irradiance_filtered(F, "
                       "vec3(0.0, 1.0, 0.0), srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, " << rho << ", "
                    << disc << "\n"
                    << "#define SREFL_HOST_CIRCLE_NEAR(F, L, I, light, k, e) srefl_floor_circle_near(F, "
                       "srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, " << rho << ", " << disc_R << "\n"
                    << kCircleBand;
            append_resolved("lib/circle_irradiance_filtered.glsl", seen, body);
            append_resolved("floor/circle_band.glsl", seen, body);
        } else if (v.sized_lights) {
            defines << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) srefl_circle_irradiance_sized(F, "
                       "vec3(0.0, 1.0, 0.0), L, I, srefl_light_size[light].x, " << disc << "\n"
                    << "#define SREFL_HOST_CIRCLE_NEAR(F, L, I, light, k, e) srefl_floor_circle_near(F, vec3(0.0), "
                       "vec3(0.0), L, I, srefl_light_size[light].x, " << disc_R << "\n"
                    << kCircleBand;
            append_resolved("lib/circle_irradiance_sized.glsl", seen, body);
            append_resolved("floor/circle_band.glsl", seen, body);
        } else if (horizontal < v.circles) {
            defines << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) srefl_circle_irradiance_exact(F, L, I, " << disc
                    << "\n";
            append_resolved("lib/circle_irradiance_exact.glsl", seen, body);
        }
        append_resolved("floor/circles.glsl", seen, body);
        terms += "srefl_floor_circles(F, L, I, light)";
    }
    if (v.spheres > 0) {
        if (v.sphere_steps > 0 && !paper) defines << "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS " << v.sphere_steps << "\n";
        defines << "#define SREFL_HOST_SPHERE_COUNT " << v.spheres << "\n";
        // Filtered edges: the paper's model has the tangency disc's hard edge, which takes the
        // disc's filter (at the light's center); the exact field falls to 0 at its edge and needs
        // none (docs/physics.md, "Filtered edges").
        if (paper && filtered) {
            defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) srefl_sphere_irradiance_paper_filtered(F, "
                       "srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, 0.0, srefl_sphere_center[k].xyz, "
                       "srefl_sphere_center[k].w, srefl_sphere_material[k].x)\n";
            append_resolved("lib/sphere_irradiance_paper_filtered.glsl", seen, body);
        } else if (v.sphere_table > 0 && !paper) {
            // The exact field, tabulated per light x sphere by the exact solver (sphere_tables.hpp),
            // read with one bilinear fetch (docs/physics.md "The sphere in one fetch").
            defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) srefl_floor_sphere_table(F, light, k)\n"
                    << "#define SREFL_HOST_UNIT_SPHERE_TABLES " << kUnitSphereTables << "\n"
                    << "#define SREFL_HOST_SAMPLER_2D_ARRAY(u) " << sampler_declaration(target, "sampler2DArray") << "\n";
            append_resolved("floor/sphere_tables.glsl", seen, body);
        } else if (sized_exact_spheres) {
            // A light with a size: the exact integral over the mirror's normals (docs/physics.md
            // "Lights with a size"); a light of radius 0 among them gets the point formula from it.
            defines << "#define SREFL_HOST_SPHERE_TERM(F, L, I, light, k) srefl_sphere_irradiance_exact_sized(F, "
                       "vec3(0.0, 1.0, 0.0), L, I, srefl_light_size[light].x, srefl_sphere_center[k].xyz, "
                       "srefl_sphere_center[k].w, srefl_sphere_material[k].x)\n";
            append_resolved("lib/sphere_irradiance_exact_sized.glsl", seen, body);
        } else {
            // Paper, a light with a size: the point formula at its center.
            defines << sphere_term_define(paper);
            append_resolved(paper ? "lib/sphere_irradiance_paper.glsl" : "lib/sphere_irradiance_exact.glsl", seen, body);
        }
        append_resolved("floor/spheres.glsl", seen, body);
        terms += std::string(terms.empty() ? "" : " + ") + "srefl_floor_spheres(F, L, I, light)";
    }
    if (v.polygons > 0) {
        // Paper: the characteristic points (the vertices' floor images from L', computed once per
        // light x polygon in double) where the patch is bounded, the exact test where not; exact:
        // the inverse test (docs/physics.md "Polygon"). A light with a size: the sized closed form
        // under both methods (the characteristic points give a sharp outline; its patch has a
        // penumbra). Filtered edges: the per-edge coverage of the pixel's footprint in quadrature
        // with the light's trace, under both methods.
        const bool patches = v.polygon_patches && !filtered && !v.sized_lights;
        const bool sized = v.sized_lights && !filtered;
        defines << "#define SREFL_HOST_POLYGON_COUNT " << v.polygons << "\n"
                << "#define SREFL_HOST_POLYGON_TERM(F, L, I, light, k) "
                << (filtered ? "srefl_floor_polygon_filtered(F, L, I, " + std::string(rho) + ", k)"
                    : sized   ? std::string("srefl_floor_polygon_sized(F, L, I, light, k)")
                    : patches ? std::string("srefl_floor_polygon_paper(F, L, I, light, k)")
                              : std::string("srefl_floor_polygon_exact(F, L, I, k)"))
                << "\n";
        append_resolved("lib/polygon_irradiance_exact.glsl", seen, body);
        if (patches) append_resolved("lib/polygon_irradiance_patch.glsl", seen, body);
        if (sized) append_resolved("lib/polygon_irradiance_sized.glsl", seen, body);
        if (filtered) append_resolved("lib/polygon_irradiance_filtered.glsl", seen, body);
        // Both rim forms behind floor/polygon_band.glsl's bound test.
        if (sized || filtered) defines << kPolygonBand;
        append_resolved("floor/polygons.glsl", seen, body);
        if (patches) append_resolved("floor/polygon_patches.glsl", seen, body);
        if (sized) append_resolved("floor/polygon_sized.glsl", seen, body);
        if (filtered) append_resolved("floor/polygons_filtered.glsl", seen, body);
        append_resolved("floor/polygon_sum.glsl", seen, body);
        terms += std::string(terms.empty() ? "" : " + ") + "srefl_floor_polygons(F, L, I, light)";
    }
    if (v.cylinders > 0) {
        // The paper has no construction for a cylinder: the exact form under both methods. A
        // light with a size: the sized form (the field's 7-point rule times the rims' strip),
        // under both methods too; a point light's source is the one it was.
        defines << "#define SREFL_HOST_CYLINDER_COUNT " << v.cylinders << "\n";
        append_resolved("lib/cylinder_irradiance_exact.glsl", seen, body);
        append_concave_faces(v, defines, seen, body);
        if (v.sized_lights) {
            defines << cylinder_sized_term_define("CYLINDER_TERM", "vec3(0.0, 1.0, 0.0)");
            append_resolved("lib/cylinder_irradiance_sized.glsl", seen, body);
        }
        append_resolved("floor/cylinders.glsl", seen, body);
        terms += std::string(terms.empty() ? "" : " + ") + "srefl_floor_cylinders(F, L, I, light)";
    }
    if (v.cones > 0) {  // the exact form under both methods and any light (docs/physics.md "Cones")
        defines << "#define SREFL_HOST_CONE_COUNT " << v.cones << "\n";
        append_resolved("lib/cone_irradiance_exact.glsl", seen, body);
        append_resolved("floor/cones.glsl", seen, body);
        terms += std::string(terms.empty() ? "" : " + ") + "srefl_floor_cones(F, L, I, light)";
    }
    defines << "#define SREFL_HOST_OBJECT_TERMS(F, L, I, light) (" << (terms.empty() ? "vec3(0.0)" : terms) << ")\n";
    append_occlusion_tail(v, defines, seen, body);
    if (v.direct_light) {
        defines << "#define SREFL_HOST_DIRECT_LIGHT 1\n";
        append_resolved("lib/point_irradiance.glsl", seen, body);
    }
    append_resolved("floor/reflected.glsl", seen, body);
    const bool trace = stage == FloorStage::view_trace_fragment;
    if ((view || trace) && v.direct_shadows) append_direct_shadows(v, defines, seen, body);
    if (trace) append_trace_kinds(v, defines, seen, body);
    append_resolved(trace                                            ? "view/trace.frag.glsl"
                    : view                                           ? "view/floor.frag.glsl"
                    : stage == FloorStage::view_irradiance_fragment ? "view/floor_irradiance.frag.glsl"
                    : stage == FloorStage::map_chunk_fragment       ? "floor/map_chunk.frag.glsl"
                                                                    : "floor/map.frag.glsl",
                    seen, body);
    const std::string text = defines.str() + body;
    return prologue(target, text) + text;
}

std::string compose_probe_shader(const FloorVariant& v, Target target, int probe_unit) {
    // The floor's per-kind files give the blocks (their floor sums go in unused: one declaration
    // of each block); the probe's give the receiver sums. Only the kinds present go in, and the
    // size code only where a light has a size (the reference's forms, host/reference/floor_map.cpp:
    // discs and polygons their sized closed forms under both methods; spheres under the paper's
    // method their tangency disc's, under the exact one the integral over the mirror's normals;
    // cylinders their sized form under both methods).
    const bool paper = v.method == Method::paper, sized = v.sized_lights;
    std::ostringstream defines;
    defines << "#define SREFL_HOST_LIGHT_COUNT " << v.lights << "\n"
            << "#define SREFL_HOST_UNIT_PROBE_RECEIVERS " << probe_unit << "\n"
            << "#define SREFL_HOST_SAMPLER_2D(u) " << sampler_declaration(target, "sampler2D") << "\n";
    std::set<std::string> seen;
    std::string body, terms, inside;
    auto add = [](std::string& sum, const std::string& term, const char* op) { sum += (sum.empty() ? "" : op) + term; };
    if (sized && (v.circles > 0 || v.polygons > 0 || v.spheres > 0 || v.cylinders > 0))
        append_resolved("floor/light_sizes.glsl", seen, body);
    // The floor's hooks (every kind's sum calls them as the floor's do).
    write_unblocked_hooks(v, defines);
    append_occlusion_head(v, seen, body);
    append_fresnel_head(v, defines, seen, body);
    if (v.circles > 0) {
        const char* disc = "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w, "
                           "srefl_circle_normal[k].w)";
        defines << "#define SREFL_HOST_CIRCLE_COUNT " << v.circles << "\n"
                << "#define SREFL_HOST_HORIZONTAL_CIRCLE_COUNT 0\n"
                << "#define SREFL_HOST_CIRCLE_PATCH_TERMS(F, L, light) vec3(0.0)\n"
                << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) 0.0\n"
                << "#define SREFL_HOST_PROBE_CIRCLE_TERM(F, N, L, I, light, k) "
                << (sized ? "srefl_circle_irradiance_sized(F, N, L, I, srefl_light_size[light].x, "
                          : "srefl_circle_irradiance_exact_at(F, N, L, I, ")
                << disc << "\n";
        append_resolved(sized ? "lib/circle_irradiance_sized.glsl" : "lib/circle_irradiance_exact_at.glsl", seen, body);
        append_resolved("floor/circles.glsl", seen, body);
        append_resolved("floor/probe_circles.glsl", seen, body);
        add(terms, "srefl_probe_circles(F, N, L, I, light)", " + ");
    }
    if (v.spheres > 0) {
        if (v.sphere_steps > 0 && !paper) defines << "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS " << v.sphere_steps << "\n";
        const char* sphere = "srefl_sphere_center[k].xyz, srefl_sphere_center[k].w, srefl_sphere_material[k].x)";
        const bool sized_paper = sized && paper, sized_exact = sized && !paper;
        defines << "#define SREFL_HOST_SPHERE_COUNT " << v.spheres << "\n"
                << "#define SREFL_HOST_PROBE_SPHERE_TERM(F, N, L, I, light, k) "
                << (sized_paper   ? "srefl_sphere_irradiance_paper_sized(F, N, L, I, srefl_light_size[light].x, "
                    : sized_exact ? "srefl_sphere_irradiance_exact_sized(F, N, L, I, srefl_light_size[light].x, "
                    : paper       ? "srefl_sphere_irradiance_paper_at(F, N, L, I, "
                                  : "srefl_sphere_irradiance_exact_at(F, N, L, I, ")
                << sphere << "\n";
        append_resolved(sized_paper   ? "lib/sphere_irradiance_paper_sized.glsl"
                        : sized_exact ? "lib/sphere_irradiance_exact_sized.glsl"
                        : paper       ? "lib/sphere_irradiance_paper_at.glsl"
                                      : "lib/sphere_irradiance_exact_at.glsl",
                        seen, body);
        append_resolved("floor/sphere_blocks.glsl", seen, body);
        append_resolved("floor/probe_spheres.glsl", seen, body);
        add(terms, "srefl_probe_spheres(F, N, L, I, light)", " + ");
        add(inside, "srefl_probe_inside_spheres(F)", " || ");
    }
    if (v.polygons > 0) {
        defines << "#define SREFL_HOST_POLYGON_COUNT " << v.polygons << "\n"
                << "#define SREFL_HOST_PROBE_POLYGON_TERM(F, N, L, I, light, V, k) "
                << (sized ? "srefl_polygon_irradiance_sized(F, N, L, I, srefl_light_size[light].x, "
                          : "srefl_polygon_irradiance_exact_at(F, N, L, I, ")
                << "srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V, int(srefl_polygon_plane[k].w), "
                   "srefl_polygon_normal[k].w)\n";
        // floor/polygons.glsl's floor form (unused here) needs its function.
        append_resolved("lib/polygon_irradiance_exact.glsl", seen, body);
        if (sized) append_resolved("lib/polygon_irradiance_sized.glsl", seen, body);
        append_resolved("floor/polygons.glsl", seen, body);
        append_resolved("floor/probe_polygons.glsl", seen, body);
        add(terms, "srefl_probe_polygons(F, N, L, I, light)", " + ");
    }
    if (v.cylinders > 0) {
        defines << "#define SREFL_HOST_CYLINDER_COUNT " << v.cylinders << "\n";
        append_resolved("lib/cylinder_irradiance_exact.glsl", seen, body);
        append_concave_faces(v, defines, seen, body);
        if (sized) {
            defines << cylinder_sized_term_define("CYLINDER_RECEIVER_TERM", "N");
            append_resolved("lib/cylinder_irradiance_sized.glsl", seen, body);
        }
        append_resolved("floor/cylinders.glsl", seen, body);
        append_resolved("floor/probe_cylinders.glsl", seen, body);
        add(terms, "srefl_probe_cylinders(F, N, L, I, light)", " + ");
        add(inside, "srefl_probe_inside_cylinders(F)", " || ");
    }
    if (v.cones > 0) {
        defines << "#define SREFL_HOST_CONE_COUNT " << v.cones << "\n";
        append_resolved("lib/cone_irradiance_exact.glsl", seen, body);
        append_resolved("floor/cones.glsl", seen, body);
        append_resolved("floor/probe_cones.glsl", seen, body);
        add(terms, "srefl_probe_cones(F, N, L, I, light)", " + ");
        add(inside, "srefl_probe_inside_cones(F)", " || ");
    }
    defines << "#define SREFL_HOST_OBJECT_TERMS(F, L, I, light) vec3(0.0)\n"
            << "#define SREFL_HOST_PROBE_TERMS(F, N, L, I, light) (" << (terms.empty() ? "0.0" : terms) << ")\n"
            << "#define SREFL_HOST_PROBE_INSIDE(F) (" << (inside.empty() ? "false" : inside) << ")\n";
    append_occlusion_tail(v, defines, seen, body);
    append_resolved("floor/reflected.glsl", seen, body);
    append_resolved("floor/probe.frag.glsl", seen, body);
    const std::string text = defines.str() + body;
    return prologue(target, text) + text;
}

std::string compose_sphere_table_fill_shader(const FloorVariant& v) {
    std::ostringstream defines;
    defines << "#define SREFL_HOST_LIGHT_COUNT " << v.lights << "\n"
            << "#define SREFL_HOST_SPHERE_COUNT " << v.spheres << "\n"
            << "#define SREFL_HOST_SPHERE_TABLE_SIZE " << v.sphere_table << "\n"
            << "#define SREFL_HOST_OBJECT_TERMS(F, L, I, light) vec3(0.0)\n";
    if (v.sphere_steps > 0) defines << "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS " << v.sphere_steps << "\n";
    // A light with a size: the table holds the integral over the mirror's normals, so the floor's
    // fetch pays for none of it.
    const char* sphere = "srefl_sphere_center[k].xyz, srefl_sphere_center[k].w, srefl_sphere_material[k].x)";
    defines << "#define SREFL_HOST_SPHERE_TABLE_TERM(F, light, k) "
            << (v.sized_lights ? "srefl_sphere_irradiance_exact_sized(F, vec3(0.0, 1.0, 0.0), srefl_light[light].xyz, "
                                 "srefl_light[light].w, srefl_light_size[light].x, "
                               : "srefl_sphere_irradiance_exact(F, srefl_light[light].xyz, srefl_light[light].w, ")
            << sphere << "\n";
    std::set<std::string> seen;
    std::string body;
    if (v.sized_lights) append_resolved("floor/light_sizes.glsl", seen, body);
    append_resolved(v.sized_lights ? "lib/sphere_irradiance_exact_sized.glsl" : "lib/sphere_irradiance_exact.glsl", seen,
                    body);
    append_resolved("floor/reflected.glsl", seen, body);
    append_resolved("floor/sphere_table_fill.frag.glsl", seen, body);
    const std::string text = defines.str() + body;
    return prologue(Target::gl330, text) + text;
}

}  // namespace srefl
