// `srefl render`: the camera's view (contract: "What the camera sees"): the floor lit directly and
// by the reflection, the mirrors showing what their reflected rays meet, the light spheres, the
// environment. `-o OUT.png`: tone-mapped (exposure, Reinhard, sRGB); `-o OUT.pfm`: linear RGB
// radiance [W/(sr m^2)], a colour PFM, each pixel the mean of --rays K x K rays (default 4: the
// GPU draws the view at K times the size and averages each K x K block).
// Options beyond the contract (additions): --cpu (the double-precision reference,
// host/reference/camera_view.hpp, K x K rays a pixel, PNG or PFM), --rays K, --reflection-only
// (the floor's reflected term alone, nothing else drawn: what the tests use to find the patch),
// --exposure X (0 or absent: host/gl/view_pass.hpp's auto_exposure) and --sphere-table N (the
// exact spheres read from N x N tables, host/gl/sphere_tables.hpp) and --no-edge-filter (the
// patch edges of one evaluation a pixel, unfiltered: the staircase, for comparison). --samples N:
// under exact and paper, N shading samples of the floor a pixel (FloorVariant::view_samples; 1 by
// default, the filtered edge); under splat its photon count. A scene whose cones may block or be
// blocked (cones_take_reference, cli.hpp) is drawn by the reference, as --cpu, saying so.
#include "cli.hpp"
#include "gl/egl_context.hpp"
#include "gl/view_pass.hpp"
#include "io/image_io.hpp"
#include "reference/camera_view.hpp"
#include "scene_file.hpp"

#include "colour/channel_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace srefl::cli {

bool ends_with(const std::string& s, const std::string& suffix);  // floor_command.cpp

namespace {

// The PNG of a linear picture (rows top-first, 3 floats a pixel), tone-mapped as the GPU's:
// exposure, Reinhard x/(1 + x), sRGB.
std::vector<std::uint8_t> tone_map(const std::vector<float>& rgb, double exposure) {
    std::vector<std::uint8_t> out(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i) {
        const double x = std::max(0.0, double(rgb[i]) * exposure);
        out[i] = srgb8(x / (1.0 + x));
    }
    return out;
}

}  // namespace

int render_command(Args args) {
    const auto out = args.value("-o");
    if (!out) throw UsageError("needs -o OUT.png or OUT.pfm");
    const bool pfm = ends_with(*out, ".pfm");
    if (!pfm && !ends_with(*out, ".png")) throw UsageError("-o: the file must end in .png or .pfm");
    int width = 960, height = 540;
    if (auto s = args.integers("--size", 2, 1, 8192)) width = (*s)[0], height = (*s)[1];
    ViewSettings settings;
    settings.method = method_arg(args);
    // --samples: the splat method's photon count (contract), which the view, drawing splat's
    // converged limit, takes no use of; under exact and paper the floor's shading samples a pixel
    // (at most 256: 16 x 16's worth).
    if (auto n = args.integer("--samples", 1, 1'000'000'000)) {
        if (settings.method != Method::splat) {
            if (*n > 256) throw UsageError("--samples: at most 256 shading samples a pixel (exact, paper)");
            settings.shading_samples = int(*n);
        }
    }
    int rays = 4;
    if (auto n = args.integer("--rays", 1, 16)) rays = int(*n);
    bool cpu = args.flag("--cpu");
    settings.filtered_edges = !args.flag("--no-edge-filter");
    settings.reflection_only = args.flag("--reflection-only");
    if (cpu && settings.reflection_only) throw UsageError("--reflection-only: not with --cpu");
    if (auto e = args.numbers("--exposure", 1)) {
        if ((*e)[0] < 0.0) throw UsageError("--exposure: must be >= 0");
        settings.exposure = (*e)[0];
    }
    if (auto n = args.integer("--sphere-table", 16, 4096)) settings.sphere_table = int(*n);
    const std::string path = args.positional("SCENE.json");
    const Scene scene = load_scene_arg(path);
    args.expect_empty();
    output_arg("-o", *out);  // before the work, not after it
    // The paper's floor never occludes (the view's GPU draws its cones); exact and splat (drawn
    // as exact) do.
    const bool occludes = settings.method != Method::paper;
    if (!cpu && cones_beyond_gpu(scene, nullptr, occludes)) {
        if (settings.reflection_only) throw UsageError("--reflection-only: not on a scene the double reference draws");
        cpu = cones_take_reference(scene, "render", nullptr, occludes);
    }
    note_paper_ignores_roughness(scene, settings.method);
    if (settings.method != Method::paper && has_rough_objects(scene))
        std::fputs("srefl: render: note: the camera view draws rough mirrors and their light as perfect mirrors in "
                   "this build (floor and probe take roughness)\n", stderr);
    if (settings.method == Method::splat)
        std::fputs("srefl: render: note: the camera view draws the splat method's floor with the exact method "
                   "(its converged limit); --samples is not used\n", stderr);
    const double exposure = settings.exposure > 0.0 ? settings.exposure : auto_exposure(scene);

    if (cpu) {
        std::vector<float> rgb = ref::view_reference(scene.colour ? channel_scene(scene, 0) : scene, settings.method, width, height, rays);
        for (int c = 1; scene.colour && c < 3; ++c) {
            const std::vector<float> ch = ref::view_reference(channel_scene(scene, c), settings.method, width, height, rays);
            for (size_t p = size_t(c); p < ch.size(); p += 3) rgb[p] = ch[p];
        }
        if (pfm) write_pfm_rgb(*out, width, height, rgb);
        else write_png_rgb(*out, width, height, tone_map(rgb, exposure));
        return 0;
    }
    auto context = EglContext::create();
    // The camera view draws splat's floor with the exact method.
    check_gpu_limits(path, scene, settings.method == Method::splat ? Method::exact : settings.method);
    if (!pfm) {
        ViewPass pass(width, height);
        if (!scene.colour) {
            pass.draw(scene, settings);
            write_png_rgb(*out, width, height, pass.read_rgb());
            return 0;
        }
        // A colour scene (colour/channel_scenes.hpp): channel c of the picture is channel c of the
        // grey picture of channel c's scene, all three at one exposure (unless --exposure gives one,
        // the auto exposure of each light at its brightest channel on the floor's brightest albedo),
        // so the hues hold.
        if (!(settings.exposure > 0.0)) {
            Scene brightest = scene;
            for (Light& l : brightest.lights) l.intensity *= std::max({l.color.x, l.color.y, l.color.z});
            const glm::dvec3 a = scene.floor_albedo_rgb;
            brightest.floor_albedo = std::max({a.x, a.y, a.z});
            settings.exposure = auto_exposure(brightest);
        }
        std::vector<std::uint8_t> rgb;
        for (int c = 0; c < 3; ++c) {
            pass.draw(channel_scene(scene, c), settings);
            const std::vector<std::uint8_t> grey = pass.read_rgb();
            if (rgb.empty()) rgb.assign(grey.size(), 0);
            for (size_t p = size_t(c); p < grey.size(); p += 3) rgb[p] = grey[p];
        }
        write_png_rgb(*out, width, height, rgb);
        return 0;
    }
    // Linear radiance; a colour scene's channel c from channel c's grey scene.
    std::vector<float> rgb;
    for (int c = 0; c < (scene.colour ? 3 : 1); ++c) {
        const LinearView view = render_view_linear(scene.colour ? channel_scene(scene, c) : scene, settings, width, height, rays);
        if (view.rays < rays && c == 0)
            std::fprintf(stderr, "srefl: render: note: %d x %d rays a pixel (the GPU's largest float picture)\n", view.rays, view.rays);
        if (!scene.colour) rgb = view.rgb;
        else {
            if (rgb.empty()) rgb.assign(view.rgb.size(), 0.0f);
            for (size_t p = size_t(c); p < view.rgb.size(); p += 3) rgb[p] = view.rgb[p];
        }
    }
    write_pfm_rgb(*out, width, height, rgb);
    return 0;
}

}  // namespace srefl::cli
