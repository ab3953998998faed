#include "compose/shader_compose.hpp"

#include "compose/compose_text.hpp"
#include "compose/glsl_sources.hpp"
#include "compose/mirror_kind.hpp"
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

}  // namespace

namespace compose {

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

// The declaration of a highp sampler of `type` on unit / binding u (a macro's body: u is its parameter).
std::string sampler_declaration(Target target, const std::string& type) {
    return target == Target::vk450 ? "layout(binding = u) uniform " + type
                                   : target == Target::es300 ? "uniform highp " + type : "uniform " + type;
}

}  // namespace compose

using compose::append_resolved;

const char* const kCircleBand = "#define SREFL_HOST_CIRCLE_BAND(near) (near)\n";
const char* const kPolygonBand = "#define SREFL_HOST_POLYGON_BAND(near) (near)\n";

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

using compose::MirrorKind;
using compose::mirror_kinds;
using compose::ShaderText;
using compose::TermsContext;

bool has_fresnel(const FloorVariant& v, const MirrorKind& kind) { return v.fresnel[size_t(kind.slot)]; }
// Whether the kind takes part in the floor's occlusion (the first kOcclusionKinds slots).
bool occludes_kind(const FloorVariant& v, const MirrorKind& kind) { return kind.slot < int(v.tested.size()); }

// Objects that block each other (docs/physics.md "Occlusion"): a variant with occlusion_mirrors
// > 0 tests each lit term's path L -> S -> F against its blockers (SreflOcclusion's mask of the
// term). Only the mirror kinds whose terms have blockers find S, and only the blocker kinds in
// some mask are tested; a variant without blocking gets none of it, and each kind's loop keeps
// its term unchanged (the hook macro is the term itself).
bool occludes(const FloorVariant& v) { return v.occlusion_mirrors > 0; }
bool tested(const FloorVariant& v, const MirrorKind& kind) { return occludes_kind(v, kind) && v.tested[size_t(kind.slot)]; }

// The objects of the kinds before `kind` (each counted where `counts` says): where its objects
// start in a block that holds the kinds in turn.
template <class Counts>
int start_of(const FloorVariant& v, const MirrorKind& kind, Counts counts) {
    int at = 0;
    for (const MirrorKind* k : mirror_kinds()) {
        if (k == &kind) break;
        at += counts(*k) ? k->count_in(v) : 0;
    }
    return at;
}

// Where a kind's objects start in SreflFresnel (draw_list's fresnel_offsets, from the variant's
// counts: each kind with Fresnel in turn, every object of it); -1 for a kind without Fresnel.
int fresnel_start(const FloorVariant& v, const MirrorKind& kind) {
    if (!has_fresnel(v, kind)) return -1;
    return start_of(v, kind, [&](const MirrorKind& k) { return has_fresnel(v, k); });
}

// The camera view's shadows of the direct light (FloorVariant::direct_shadows): per kind drawn, its
// visibility product (glsl/view/shadow_*.glsl) with the term the lights need: the segment test
// F -> L (a point), or the soft-shadow closed form where the light has a size (cylinders and
// cones: hard from the light's center, no closed form). SREFL_HOST_DIRECT_VISIBILITY(F, L, light) multiplies them.
void append_direct_shadows(const FloorVariant& v, ShaderText& text) {
    const bool sized = v.sized_lights;
    if (sized) text.file("floor/light_sizes.glsl");
    std::string product;
    for (const MirrorKind* kind : mirror_kinds()) {
        if (kind->count_in(v) == 0) continue;
        const std::string shape = kind->shape, plural = kind->plural;
        if (kind->shadow_args) {
            const std::string args = kind->shadow_args;
            const std::string hard = "srefl_segment_meets_" + shape + "(F, L, " + args + ")";
            const std::string closed = "srefl_" + shape + "_light_visibility(F, L, srefl_light_size[light].x, " + args + ")";
            text.defines << "#define SREFL_HOST_" << kind->macro << "_SHADOW" << kind->shadow_parameters << " "
                         << (sized ? "(srefl_light_size[light].x > 0.0 ? " + closed + " : (" + hard + " ? 0.0 : 1.0))"
                                   : "(" + hard + " ? 0.0 : 1.0)")
                         << "\n";
        }
        // The host's macro calls the segment test and the closed form; a hard shadow's file includes its test.
        if (kind->shadow_args) text.file("lib/segment_meets_" + shape + ".glsl");
        if (sized && kind->shadow_args) text.file("lib/" + shape + "_light_visibility.glsl");
        text.file("view/shadow_" + plural + ".glsl");
        product += (product.empty() ? "" : " * ") + std::string("srefl_view_") + plural + "_visibility(F, L" +
                   (kind->shadow_args ? ", light)" : ")");
    }
    text.defines << "#define SREFL_HOST_DIRECT_VISIBILITY(F, L, light) (" << (product.empty() ? "1.0" : product) << ")\n";
}

// The camera view's rays (FloorStage::view_trace_fragment): each kind's intersection (glsl/view/trace_*.glsl)
// and, where some light has a radius, the light spheres'; SREFL_HOST_TRACE_OBJECTS calls them.
void append_trace_kinds(const FloorVariant& v, ShaderText& text) {
    text.file("view/trace_hit.glsl");
    std::string calls;
    for (const MirrorKind* kind : mirror_kinds()) {
        if (kind->count_in(v) == 0) continue;
        text.file(std::string("view/trace_") + kind->plural + ".glsl");
        calls += std::string(" srefl_trace_") + kind->plural + "(o, d, skip, t0, h);";
    }
    if (v.sized_lights) {
        text.file("floor/light_sizes.glsl");
        text.file("view/trace_lights.glsl");
        calls += " srefl_trace_lights(o, d, t0, h);";
    }
    if (!v.direct_shadows) text.defines << "#define SREFL_HOST_DIRECT_VISIBILITY(F, L, light) 1.0\n";
    text.defines << "#define SREFL_HOST_TRACE_OBJECTS(o, d, skip, t0, h)" << calls << "\n";
    // Fresnel's factor at a mirror the ray meets, where some kind has it: SREFL_HOST_TRACE_FRESNEL_AT
    // holds the first four kinds' starts, SREFL_HOST_TRACE_FRESNEL_CONES_AT the cones' where they have it.
    std::string at;
    bool any = false;
    for (const MirrorKind* kind : mirror_kinds()) {
        if (kind->slot < 4) at += std::string(kind->slot ? ", " : "") + std::to_string(fresnel_start(v, *kind));
        any = any || has_fresnel(v, *kind);
    }
    if (!any) {
        text.defines << "#define SREFL_HOST_TRACE_FRESNEL(id, c) 1.0\n";
    } else {
        text.defines << "#define SREFL_HOST_TRACE_FRESNEL_AT ivec4(" << at << ")\n";
        if (has_fresnel(v, compose::kCones))
            text.defines << "#define SREFL_HOST_TRACE_FRESNEL_CONES_AT " << fresnel_start(v, compose::kCones) << "\n";
        text.defines << "#define SREFL_HOST_TRACE_FRESNEL(id, c) srefl_trace_fresnel(id, c)\n";
        text.file("view/trace_fresnel.glsl");
    }
}

// Fresnel's block, formulas and factors (glsl/floor/fresnel.glsl), before the kinds' files; none
// where no drawn object has Fresnel.
void append_fresnel_head(const FloorVariant& v, ShaderText& text) {
    int count = 0;
    bool any = false;
    for (const MirrorKind* kind : mirror_kinds())
        if (has_fresnel(v, *kind)) count += kind->count_in(v), any = true;
    if (!any) return;
    const std::string schlick = "srefl_fresnel_schlick(f.y, c)", complex = "srefl_fresnel_complex(f.y, f.z, c)";
    text.defines << "#define SREFL_HOST_FRESNEL_COUNT " << std::max(count, 1) << "\n"
                 << "#define SREFL_HOST_FRESNEL(f, c) "
                 << (v.fresnel_schlick && v.fresnel_complex
                         ? "((f).x == 1.0 ? " + schlick + " : (f).x == 2.0 ? " + complex + " : 1.0)"
                     : v.fresnel_schlick ? "((f).x == 1.0 ? " + schlick + " : 1.0)"
                                         : "((f).x == 2.0 ? " + complex + " : 1.0)")
                 << "\n";
    if (v.fresnel_schlick) text.file("lib/fresnel_schlick.glsl");
    if (v.fresnel_complex) text.file("lib/fresnel_complex.glsl");
    text.file("floor/fresnel.glsl");
    for (const MirrorKind* kind : mirror_kinds())
        if (has_fresnel(v, *kind)) text.file(kind->fresnel_file);
}

// The defines of the hooks of every kind present (the kinds' loops name them).
void write_unblocked_hooks(const FloorVariant& v, std::ostringstream& defines) {
    for (const MirrorKind* kind : mirror_kinds()) {
        if (kind->count_in(v) == 0 || !kind->reflection_point) continue;
        defines << compose::unblocked_hook(v, *kind, kind->macro, kind->reflection_point);
        if (kind->more_hooks) kind->more_hooks(v, defines);
    }
}

// What goes before the kinds' files: the hook's declaration and the reflection points it finds.
void append_occlusion_head(const FloorVariant& v, ShaderText& text) {
    if (!occludes(v)) return;
    text.file("floor/occlusion_hook.glsl");
    for (const MirrorKind* kind : mirror_kinds())
        if (tested(v, *kind))
            for (const char* file : kind->reflection_point_files)
                if (file) text.file(file);
}

// What goes after them: SreflOcclusion, the blocker kinds' tests, the hook's definition.
void append_occlusion_tail(const FloorVariant& v, ShaderText& text) {
    if (!occludes(v)) return;
    int at = 0;
    std::string any;
    auto blockers = [&](const MirrorKind& kind) { return occludes_kind(v, kind) ? v.blockers[size_t(kind.slot)] : 0; };
    for (const MirrorKind* kind : mirror_kinds()) {
        const int n = blockers(*kind);
        if (n == 0) continue;
        text.defines << "#define SREFL_HOST_BLOCKING_" << kind->macro << "_COUNT " << n << "\n"
                     << "#define SREFL_HOST_BLOCKING_" << kind->macro << "_AT " << at << "\n";
        at += n * kBlockerVec4s[kind->slot];
        any += (any.empty() ? "" : " || ") + std::string("srefl_blocked_by_") + kind->plural + "(L, Sa, Sb, F, m." +
               "xyzw"[kind->slot] + ")";
    }
    text.defines << "#define SREFL_HOST_OCCLUSION_TERMS " << v.lights * v.occlusion_mirrors << "\n"
                 << "#define SREFL_HOST_BLOCKER_VEC4S " << std::max(at, 1) << "\n"
                 << "#define SREFL_HOST_BLOCKER_TESTS(L, Sa, Sb, F, m) (" << (any.empty() ? "false" : any) << ")\n";
    text.file("floor/occlusion_block.glsl");
    for (const MirrorKind* kind : mirror_kinds())
        if (blockers(*kind) > 0) text.file(std::string("floor/blocking_") + kind->plural + ".glsl");
    text.file("floor/occlusion.glsl");
}

}  // namespace

namespace compose {

std::string finished(Target target, const ShaderText& text) {
    const std::string all = text.defines.str() + text.body;
    return prologue(target, all) + all;
}

std::string unblocked_hook(const FloorVariant& v, const MirrorKind& kind, const std::string& name, const std::string& point,
                           const char* parameters, const std::string& fresnel_call) {
    // Fresnel (glsl/floor/fresnel.glsl): where the kind has an object with Fresnel, the hook's
    // term scaled by F(theta) at its reflection point.
    auto scaled = [&](const std::string& term) {
        if (!has_fresnel(v, kind)) return term;
        const std::string call = fresnel_call.empty() ? kind.fresnel_call : fresnel_call;
        const size_t at = call.find('%');
        return call.substr(0, at) + term + call.substr(at + 1) + ", " + std::to_string(fresnel_start(v, kind)) + " + (k))";
    };
    const std::string head = "#define SREFL_HOST_" + name + "_UNBLOCKED" + parameters + " ";
    if (!occludes(v) || !tested(v, kind)) return head + scaled("(e)") + "\n";
    // S is found only where the term is lit (the ternary: a GPU skips the solve there).
    const int offset = start_of(v, kind, [](const MirrorKind&) { return true; });
    return head +
           scaled("srefl_floor_unblocked(e, L, (e) > 0.0 ? " + point + " : vec4(0.0), F, (light) * " +
                  std::to_string(v.occlusion_mirrors) + " + " + std::to_string(offset) + " + (k))") +
           "\n";
}

}  // namespace compose

std::string compose_floor_shader(const FloorVariant& v, FloorStage stage, Target target) {
    if (stage == FloorStage::fullscreen_vertex) return compose_shader("", "floor/fullscreen.vert.glsl", target);
    if (stage == FloorStage::view_vertex) return compose_shader("", "view/floor.vert.glsl", target);
    if (stage == FloorStage::footprint_vertex)
        return compose_shader("#define SREFL_HOST_FOOTPRINT_CORNERS " + std::to_string(kMaxFootprintCorners) + "\n",
                              "floor/footprint.vert.glsl", target);

    // Only the files of the kinds present and of the method chosen go in, so the source holds no
    // code, and no comment, of what the scene does not use.
    const bool paper = v.method == Method::paper;
    ShaderText text;
    text.defines << "#define SREFL_HOST_LIGHT_COUNT " << v.lights << "\n"
                 << "#define SREFL_HOST_BASE_SUBSAMPLES " << (v.subsamples > 1 ? v.subsamples : 1) << "\n"
                 << "#define SREFL_HOST_EDGE_SUBSAMPLES " << (v.subsamples > 1 ? ref::kEdgeSubsamples : 1) << "\n";
    // The real-time passes' filtered edges: the footprint's globals first, the terms read them.
    const bool view = stage == FloorStage::view_fragment;
    const bool filtered = v.filtered_edges && (view || v.subsamples <= 1);
    if (filtered) {
        const bool strips = view && v.footprint_strips;
        text.defines << "#define SREFL_HOST_FOOTPRINT_MAX_STRIPS " << (strips ? kFootprintMaxStrips : 1) << "\n";
        if (strips)
            text.defines << "#define SREFL_HOST_FOOTPRINT_STRIP_ASPECT " << std::fixed << std::setprecision(3)
                         << kFootprintStripAspect << std::defaultfloat << "\n";
        text.file("floor/pixel_footprint.glsl");
    }
    // The lights' radii, where some kind's term reads them (each row says).
    bool reads_size = false;
    for (const MirrorKind* kind : mirror_kinds())
        reads_size = reads_size || (kind->count_in(v) > 0 && kind->floor_reads_light_size && kind->floor_reads_light_size(v));
    if (v.sized_lights && reads_size) text.file("floor/light_sizes.glsl");
    text.defines << "#define SREFL_HOST_FLOOR_REFLECTED(F, Fx, Fy, g) "
                 << (filtered ? "srefl_floor_reflected_filtered(F, Fx, Fy, g)" : "srefl_floor_reflected(F)") << "\n";
    if (view) text.defines << "#define SREFL_HOST_VIEW_SAMPLES " << std::max(1, v.view_samples) << "\n";
    write_unblocked_hooks(v, text.defines);
    append_occlusion_head(v, text);
    append_fresnel_head(v, text);
    TermsContext context{v, text, target, paper, filtered, v.sized_lights ? "srefl_light_size[light].x" : "0.0"};
    std::string terms;
    for (const MirrorKind* kind : mirror_kinds()) {
        if (kind->count_in(v) == 0) continue;
        kind->floor_terms(context);
        text.file(std::string("floor/") + kind->plural + ".glsl");
        terms += (terms.empty() ? "" : " + ") + std::string("srefl_floor_") + kind->plural + "(F, L, I, light)";
    }
    text.defines << "#define SREFL_HOST_OBJECT_TERMS(F, L, I, light) (" << (terms.empty() ? "vec3(0.0)" : terms) << ")\n";
    append_occlusion_tail(v, text);
    if (v.direct_light) {
        text.defines << "#define SREFL_HOST_DIRECT_LIGHT 1\n";
        text.file("lib/point_irradiance.glsl");
    }
    text.file("floor/reflected.glsl");
    const bool trace = stage == FloorStage::view_trace_fragment;
    if ((view || trace) && v.direct_shadows) append_direct_shadows(v, text);
    if (trace) append_trace_kinds(v, text);
    text.file(trace                                            ? "view/trace.frag.glsl"
              : view                                           ? "view/floor.frag.glsl"
              : stage == FloorStage::view_irradiance_fragment ? "view/floor_irradiance.frag.glsl"
              : stage == FloorStage::map_chunk_fragment       ? "floor/map_chunk.frag.glsl"
                                                              : "floor/map.frag.glsl");
    return compose::finished(target, text);
}

std::string compose_probe_shader(const FloorVariant& v, Target target, int probe_unit) {
    // The floor's per-kind files give the blocks (their floor sums go in unused: one declaration
    // of each block); the probe's give the receiver sums. Only the kinds present go in, and the
    // size code only where a light has a size (each kind's row: the reference's forms,
    // host/reference/floor_map.cpp).
    ShaderText text;
    text.defines << "#define SREFL_HOST_LIGHT_COUNT " << v.lights << "\n"
                 << "#define SREFL_HOST_UNIT_PROBE_RECEIVERS " << probe_unit << "\n"
                 << "#define SREFL_HOST_SAMPLER_2D(u) " << compose::sampler_declaration(target, "sampler2D") << "\n";
    bool reads_size = false;
    for (const MirrorKind* kind : mirror_kinds())
        reads_size = reads_size || (kind->count_in(v) > 0 && kind->probe_reads_light_size);
    if (v.sized_lights && reads_size) text.file("floor/light_sizes.glsl");
    // The floor's hooks (every kind's sum calls them as the floor's do).
    write_unblocked_hooks(v, text.defines);
    append_occlusion_head(v, text);
    append_fresnel_head(v, text);
    TermsContext context{v, text, target, v.method == Method::paper, false, "0.0"};
    std::string terms, inside;
    auto add = [](std::string& sum, const std::string& term, const char* op) { sum += (sum.empty() ? "" : op) + term; };
    for (const MirrorKind* kind : mirror_kinds()) {
        if (kind->count_in(v) == 0) continue;
        kind->probe_terms(context);
        const std::string plural = kind->plural;
        text.file("floor/probe_" + plural + ".glsl");
        add(terms, "srefl_probe_" + plural + "(F, N, L, I, light)", " + ");
        if (kind->probe_inside) add(inside, "srefl_probe_inside_" + plural + "(F)", " || ");
    }
    text.defines << "#define SREFL_HOST_OBJECT_TERMS(F, L, I, light) vec3(0.0)\n"
                 << "#define SREFL_HOST_PROBE_TERMS(F, N, L, I, light) (" << (terms.empty() ? "0.0" : terms) << ")\n"
                 << "#define SREFL_HOST_PROBE_INSIDE(F) (" << (inside.empty() ? "false" : inside) << ")\n";
    append_occlusion_tail(v, text);
    text.file("floor/reflected.glsl");
    text.file("floor/probe.frag.glsl");
    return compose::finished(target, text);
}

}  // namespace srefl
