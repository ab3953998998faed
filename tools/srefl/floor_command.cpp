// `srefl floor`: the floor's reflected irradiance seen straight from above (contract).
#include "draw/gpu_limits.hpp"
#include "draw/occlusion_pairs.hpp"
#include "draw/pack_blocks.hpp"
#include "cli.hpp"
#include "colour/channel_scenes.hpp"
#include "gl/egl_context.hpp"
#include "gl/gl_program.hpp"
#include "gl/map_pass.hpp"
#include "gl/splat_pass.hpp"
#include "io/image_io.hpp"
#include "reference/floor_map.hpp"
#include "reference/photon_tracer.hpp"
#include "scene_file.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>

namespace srefl::cli {

FloorGrid grid_args(Args& args) {
    FloorGrid grid;
    if (auto e = args.numbers("--extent", 4)) {
        grid.x0 = (*e)[0], grid.z0 = (*e)[1], grid.x1 = (*e)[2], grid.z1 = (*e)[3];
        if (!(grid.x1 > grid.x0) || !(grid.z1 > grid.z0)) throw UsageError("--extent: needs X1 > X0 and Z1 > Z0");
    }
    if (auto s = args.integers("--size", 2, 1, 16384)) grid.width = (*s)[0], grid.height = (*s)[1];
    if (!(grid.dx() > 0.0) || !(grid.dz() > 0.0) || !std::isfinite(grid.dx()) || !std::isfinite(grid.dz()))
        throw UsageError("--extent: too small or too large for the --size");
    return grid;
}

namespace {

std::size_t max_uniform_block_bytes() {  // of the current context
    GLint bytes = 0;
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &bytes);
    return std::size_t(std::max(bytes, 0));
}

void refuse(const std::string& path, const std::string& error) {
    if (!error.empty()) throw SceneFileError(path + ": " + error);
}

// The floor map's occlusion pairs are decided over its extent (draw/draw_list.cpp): fewer objects
// may block than the scene holds. Where the scene's counts pass the occlusion limits and the map's
// table is cheap to make (lights x objects^2 tests at most), the map's own draw list decides, by
// the packer's check; past that budget (341 cylinders x 1024 lights: minutes) the counts do.
constexpr double kDecidedPairsBudget = 1e6;

void check_floor_gpu_limits(const std::string& path, const Scene& scene, Method method, const FloorGrid& grid) {
    const double n = double(scene.objects.size());
    if (occlusion_limit_error(scene, method).empty() || double(scene.lights.size()) * n * n > kDecidedPairsBudget)
        return check_gpu_limits(path, scene, method);
    try {
        pack_floor_blocks(map_draw_list(scene, method, grid), glm::dvec3(0.0));
    } catch (const BlockLimitError& e) {
        throw SceneFileError(path + ": objects: " + e.what());
    }
    refuse(path, pair_limit_error(scene, method, max_uniform_block_bytes()));
}

}  // namespace

const char* cones_beyond_gpu(const Scene& scene, const FloorGrid* extent, bool occludes) {
    auto is_cone = [](const Object& o) { return o.type == ObjectType::cone; };
    const bool may_occlude = extent ? scene_may_occlude(scene, extent->x0, extent->z0, extent->x1, extent->z1)
                                    : scene.occlusion && scene.objects.size() > 1;
    // A cone's inner face (any method): the double reference's cone_faces.hpp alone draws it.
    if (std::any_of(scene.objects.begin(), scene.objects.end(),
                    [&](const Object& o) { return is_cone(o) && has_inner_face(o); }))
        return "draw no cone's inner face";
    return occludes && may_occlude && std::any_of(scene.objects.begin(), scene.objects.end(), is_cone) ? "do not occlude with cones"
                                                                                         : nullptr;
}

bool cones_take_reference(const Scene& scene, const char* command, const FloorGrid* extent, bool occludes) {
    const char* why = cones_beyond_gpu(scene, extent, occludes);
    if (!why) return false;
    std::fprintf(stderr, "srefl: %s: note: the GPU passes %s yet: the double reference (--cpu) computes this scene\n",
                 command, why);
    return true;
}

void refuse_cones_beyond_gpu_in_view(const std::string& path, const Scene& scene) {
    const char* why = cones_beyond_gpu(scene, nullptr);
    if (!why) return;
    for (size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].type == ObjectType::cone)
            throw SceneFileError(path + ": objects[" + std::to_string(i) + "]: the window's GPU passes " + why +
                                 " yet in this build (srefl render draws this scene with the double reference)");
}

void check_gpu_limits(const std::string& path, const Scene& scene, Method method, bool context_current) {
    refuse(path, gpu_limit_error(scene, method, context_current ? max_uniform_block_bytes() : 0));
}

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A valid scene's map is finite (the ranges checked at load, docs/usage.md "Limits"); an Inf
// left is irradiance past float32 (a sphere's reflection, which has no load-time bound): the
// scene's, exit 2. A NaN is a fault of srefl's.
void check_finite(const Image& image, const std::string& scene_path) {
    size_t inf = 0, nan = 0;
    for (float v : image.pixels) inf += std::isinf(v), nan += std::isnan(v);
    if (nan) throw std::runtime_error("internal error: the map holds " + std::to_string(nan) + " NaN");
    if (inf)
        throw SceneFileError(scene_path + ": the reflected irradiance passes float32's range (3.4e38 W/m2) at " +
                             std::to_string(inf) + " pixels: lower the intensity");
}

int floor_command(Args args) {
    const auto out = args.value("-o");
    if (!out) throw UsageError("needs -o OUT.pfm or -o OUT.png");
    if (!ends_with(*out, ".pfm") && !ends_with(*out, ".png")) throw UsageError("-o: the file must end in .pfm or .png");
    const FloorGrid grid = grid_args(args);
    const Method method = method_arg(args);
    const long long samples = args.integer("--samples", 1, 1'000'000'000).value_or(1'000'000);
    const bool cpu_flag = args.flag("--cpu");
    const std::string path = args.positional("SCENE.json");
    const Scene scene = load_scene_arg(path);
    args.expect_empty();
    output_arg("-o", *out);  // before the work, not after it
    note_paper_ignores_roughness(scene, method);
    const bool cpu =
        cpu_flag || (method != Method::splat && cones_take_reference(scene, "floor", &grid));

    // Rough mirrors have no GPU form in this build: the double reference draws them (exact; the
    // splat method's photon tracer samples their microfacets).
    const bool rough_on_cpu = !cpu && method != Method::paper && has_rough_objects(scene);
    if (rough_on_cpu)
        std::fputs("srefl: note: rough mirrors are evaluated by the double-precision reference (as --cpu) in this "
                   "build\n", stderr);
    // A colour scene is three grey ones (colour/channel_scenes.hpp): one map per channel.
    std::vector<Image> maps;
    if (cpu || rough_on_cpu) {  // the double-precision reference; the brute force's twin is the photon tracer
        maps = channel_maps(scene, [&](const Scene& s) {
            return method == Method::splat ? ref::trace_photons(s, grid, samples, 1) : ref::floor_map(s, method, grid);
        });
    } else {
        // The GPU brute force (glsl/splat/) intersects discs and spheres only.
        for (size_t i = 0; method == Method::splat && i < scene.objects.size(); ++i)
            if (scene.objects[i].type == ObjectType::polygon || scene.objects[i].type == ObjectType::cylinder ||
                scene.objects[i].type == ObjectType::cone)
                throw SceneFileError(path + ": objects[" + std::to_string(i) + "]: --method splat takes " +
                                     to_string(scene.objects[i].type) + " objects with --cpu only in this build");
        // Its photons take no Fresnel factor yet (the --cpu tracer's do, per photon).
        for (size_t i = 0; method == Method::splat && i < scene.objects.size(); ++i)
            if (scene.objects[i].fresnel.kind != FresnelKind::none)
                throw SceneFileError(path + ": objects[" + std::to_string(i) +
                                     "].fresnel: --method splat takes Fresnel with --cpu only in this build");
        auto context = EglContext::create();
        check_floor_gpu_limits(path, scene, method, grid);
        // The GPU floor pass occludes (docs/physics.md "Occlusion"); the GPU photon splat does not
        // yet (its --cpu twin, the photon tracer, does): say so where it matters.
        if (method == Method::splat && scene_may_occlude(scene, grid.x0, grid.z0, grid.x1, grid.z1))
            std::fprintf(stderr, "srefl: note: objects of this scene may block each other's light; the GPU splat "
                                 "does not occlude yet (--method exact and --cpu do; or set \"occlusion\": false)\n");
        maps = channel_maps(scene, [&](const Scene& s) {
            return method == Method::splat ? SplatPass(s, grid, samples).render() : MapPass(s, method, grid).render();
        });
    }
    for (const Image& map : maps) check_finite(map, path);
    if (maps.size() == 3) {
        if (ends_with(*out, ".pfm")) write_pfm_rgb(*out, maps);
        else write_png_tonemapped_rgb(*out, maps);
    } else if (ends_with(*out, ".pfm")) {
        write_pfm(*out, maps[0]);
    } else {
        write_png_tonemapped(*out, maps[0]);
    }
    return 0;
}

}  // namespace srefl::cli
