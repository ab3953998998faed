// The camera view's frame as the host prepares it, GL-free: what ViewPass draws (the objects
// culled by the floor the camera sees, the variants, the blocks' bytes, the footprint split, the
// rays' draw list), built once for a scene and rebuilt only in the parts that depend on what
// moved (PreparedView::update). ViewPass uploads what was rebuilt; a frame where nothing moved
// is its draw calls alone.
#pragma once
#include "draw/draw_list.hpp"
#include "draw/pack_blocks.hpp"
#include "compose/shader_compose.hpp"
#include "scene.hpp"
#include "shader_interface.hpp"
#include "view/view_settings.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <vector>

namespace srefl {

// What of the camera view depends on the camera, given the origin and the floor quad (which follow
// the objects and lights): the clip matrix, the floor it sees, whether its pixels' footprints split.
struct ViewSight {
    glm::dvec3 origin{0.0};  // view_origin
    float half = 0.0f;       // the floor quad's (view_floor_half)
    glm::mat4 clip{1.0f};    // view_clip_matrix, as the shaders take it
    std::optional<FloorGrid> seen;  // visible_floor, in world coordinates
    // view_splits_footprints, where asked for (has_splits; filtered edges only read it).
    bool has_splits = false, splits = false;
};
ViewSight view_sight(const Scene& scene, int width, int height, bool splits);

// The camera view's floor as ViewPass::draw compiles it at width x height: the objects drawn
// (culled by the visible floor, or all where shadows are compiled in) and the variant of its
// one-pass floor shader (FloorStage::view_fragment, one evaluation a fragment; `srefl shader
// --realtime` prints it). Where footprints apply, draw splits the same terms into the irradiance
// pass and its footprint draws instead.
struct ViewFloor {
    DrawList drawn;
    FloorVariant variant;
};
ViewFloor view_floor(const Scene& scene, const ViewSettings& settings, int width, int height);
ViewFloor view_floor(const Scene& scene, const ViewSettings& settings, const ViewSight& sight);

// The camera view's rays as ViewPass::draw compiles them (FloorStage::view_trace_fragment, drawn
// over the floor): every object and light, none culled (a reflected ray may meet the floor
// anywhere), the direct light's shadows always on where there are objects, one evaluation a ray.
ViewFloor view_trace(const Scene& scene, const ViewSettings& settings);

// One bounded object's terms over its footprint (draw/footprint_terms.hpp), as the view adds
// them to its irradiance target: its variant and its SreflFootprint block.
struct ViewFootprint {
    DrawList drawn;
    FloorVariant variant;
    PackedBlock block;
    int corners = 0;
};

// What a frame of the view draws. Positions relative to sight.origin.
struct ViewFrame {
    ViewSight sight;
    double sphere_cutoff = 0.0;  // the scene blocks' (ViewSettings::sphere_cutoff)
    ViewFloor floor;     // view_floor: the one-pass floor
    // SreflLightSizes alone, where the direct light's shadows read the lights' radii and no
    // scene block holds them (no disc, polygon, sphere or cylinder drawn).
    std::optional<PackedBlock> light_sizes;
    // The footprint route (ViewSettings::footprints where footprints_apply and some term is
    // bounded, or a negative margin): the full floor's terms into the irradiance target, then each
    // bounded object added over its footprint; false: the one-pass floor.
    bool by_footprints = false;
    int footprint_terms = 0;  // the bounded terms the split found
    ViewFloor full_floor;
    std::vector<ViewFootprint> footprints;
    ViewStd140 view{};        // SreflView: the clip, the floor quad, the shading
    ViewStd140 terms_view{};  // the same without the direct light, for the footprints' draws
    // The rays (none with reflection_only): their draw list and variant, the light spheres' radii
    // where no object's block holds them, SreflTrace.
    ViewFloor trace;
    std::optional<PackedBlock> trace_light_sizes;
    PackedBlock trace_block{kBindingTrace, kBlockTrace, {}};
};

// The parts of a ViewFrame that PreparedView::update rebuilds together (bits).
enum ViewPart : unsigned {
    kViewPartFloor = 1,       // floor, light_sizes, the footprint route: the objects culled by the floor seen
    kViewPartViewBlock = 2,   // view, terms_view
    kViewPartTrace = 4,       // trace, trace_light_sizes
    kViewPartTraceBlock = 8,  // trace_block
    kViewPartsAll = 15,
};

// How many times each part was rebuilt: the first frame builds each once, a frame where nothing
// moved adds none.
struct ViewRebuilds {
    int floor = 0, view_block = 0, trace = 0, trace_block = 0;
};

class PreparedView {
public:
    PreparedView(int width, int height) : width_(width), height_(height) {}

    // Brings the frame to `scene` under `settings` and returns the parts rebuilt (0: none).
    // Everything the first time, after a change of settings or where a light or an object changed
    // (the origin, the floor quad, the culling and every block follow them). The camera alone:
    // the floor's part (the culling by the floor it sees, its shadows, footprint strips and
    // margins) and both small blocks; the rays' draw list stays. The view's sight is computed
    // again only where the camera, the origin or the floor quad changed. The albedo alone: the
    // view block; the environment alone: the rays' block.
    unsigned update(const Scene& scene, const ViewSettings& settings);
    // The next update rebuilds everything (after a failed upload).
    void reset() { prepared_ = false; }

    const ViewFrame& frame() const { return frame_; }
    const ViewRebuilds& rebuilds() const { return rebuilds_; }

private:
    int width_, height_;
    bool prepared_ = false;
    Scene scene_;  // what frame_ was prepared from
    ViewSettings settings_;
    ViewFrame frame_;
    ViewRebuilds rebuilds_;
};

}  // namespace srefl
