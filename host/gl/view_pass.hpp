// The camera's view of a scene (`srefl render`, `srefl view`): the floor lit by the lights
// directly and by the objects' reflection (the composed floor shader, FloorStage::view_*), the
// objects as mirrors, a marker at each light; tone-mapped, sRGB, multisampled. Reused by the
// window: draw() into the pass's framebuffer, then read_rgb() or blit_to() the window's.
// Needs a current OpenGL 3.3+ core context.
//
// The camera (scene.camera): a pinhole at `position` looking at `target`, up +y (a camera looking
// straight up or down takes +x as its right: ref::camera_frame), vertical field of view fov_deg,
// aspect width/height: glm's lookAt and perspective. Pixel (i, j), row j = 0 at the top, sees NDC x = (2 (i + 0.5)/W - 1),
// y = (1 - 2 (j + 0.5)/H).
#pragma once
#include "floor_grid.hpp"
#include "gl/gl_object.hpp"
#include "gl/scene_uniforms.hpp"
#include "compose/shader_compose.hpp"
#include "shader_interface.hpp"
#include "gl/sphere_tables.hpp"
#include "scene.hpp"

#include <GL/gl.h>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace srefl {

// The side of the real-time defaults' sphere tables under a light with a size (ViewSettings).
constexpr int kSizedSphereTable = 256;

struct ViewSettings {
    Method method = Method::exact;  // the floor's reflection: paper or exact (splat draws exact)
    bool reflection_only = false;   // floor shows the reflected term alone; no direct light, no objects
    double exposure = 0.0;          // radiance multiplier before Reinhard; 0: auto_exposure(scene)
    // The spheres' per-fragment early-out: skip the solve where E < 1e-3 of its peak
    // (ref::sphere_cutoff_radius), below what 8 bits show after tone mapping.
    double sphere_cutoff = 1e-3;
    // Draw each bounded object's terms over its footprint only (issue 15): the floor's
    // irradiance goes to a float target (the direct light and unbounded terms over the whole
    // floor, each bounded object added over its footprint), then is shaded and tone-mapped.
    // A scene with no bounded term draws the one-pass floor.
    // false: the one-pass floor (every term on every floor fragment).
    bool footprints = true;
    // The footprints' margin beyond the lit region, in pixels of the view (a filtered edge's reach).
    // Negative: every term over the full floor, through the same irradiance target (a reference).
    double footprint_margin_pixels = 1.0;
    // The direct light's shadows where some object may cast one on the visible floor
    // (draw/shadow_pairs.hpp); false: unshadowed direct light.
    bool shadows = true;
    // The exact spheres tabulated at n x n per light x sphere (gl/sphere_tables.hpp: one fetch a
    // fragment; filled again only when a light or a sphere moves); 0: solved per fragment.
    int sphere_table = 0;
    // Where a drawn light has a size and sphere_table is 0: the exact spheres' integral over the
    // light read from tables of this side (filled by the same integral), not solved per fragment
    // (its ~600x a PBR floor's cost by ACO's estimate; docs/physics.md "The sphere in one fetch").
    // 0: solved per fragment.
    int sized_sphere_table = kSizedSphereTable;
    // The flat mirrors' patch edges filtered over each pixel's footprint on the floor
    // (FloorVariant::filtered_edges, docs/physics.md "Filtered edges"); false: the staircase of one
    // evaluation at the pixel's center.
    bool filtered_edges = true;
    int shading_samples = 1;  // FloorVariant::view_samples: the floor's reflected term at N points a pixel
    // Linear radiance out (a pass made with linear = true: `render -o OUT.pfm`), not tone-mapped.
    bool linear = false;
};

// An exposure that maps the brightest floor point under a light to x = 2 on the Reinhard curve
// (display 0.67): 2 / (albedo/pi * max_k I_k / y_k^2). 1 when no light is above the floor.
double auto_exposure(const Scene& scene);

// Clip from world coordinates relative to `origin`, as the view draws them (see the top).
glm::dmat4 view_clip_matrix(const Camera& camera, glm::dvec3 origin, int width, int height);

// The part of the floor square [-half, half]^2 (relative to the view's origin) the camera sees, as
// a rectangle for culling the reflection terms (cull's extent): the bounding box of a 129 x 129
// grid of the square's points inside the frustum, grown by one grid step. nullopt when fewer
// than 16 grid points are inside (a grazing view: too little to tell; cull nothing by view).
std::optional<FloorGrid> visible_floor(const glm::dmat4& clip, double half);

// The longest pixel footprint, length over width (|longer step|^2 / |Fx x Fy|, the steps of the
// floor point between neighbouring pixels), over the floor square [-half, half]^2 (relative to the
// view's origin) as a width x height view sees it: sampled at 65 x 65 window points, borders
// included, with exact steps (central differences of the rays' hits, 1e-3 pixel). 0 where the
// view sees no floor, infinity where a sample's pixel reaches past the horizon. The view splits
// footprints where it exceeds kFootprintStripAspect / 1.25 (view_splits_footprints; the margin
// is for the footprints between the samples).
double view_footprint_aspect(const glm::dmat4& clip, double half, int width, int height);

// The view's floor quad, [-half, half]^2 about the view's origin: half = 50 beyond every object
// and light.
double view_floor_half(const Scene& scene, glm::dvec3 origin);

// Whether the view of `scene` at width x height splits its pixels' footprints
// (FloorVariant::footprint_strips): view_footprint_aspect of its floor quad over
// kFootprintStripAspect / 1.25.
bool view_splits_footprints(const Scene& scene, int width, int height);

// The origin the view's floor shader works relative to: the objects' centroid on y = 0 (the
// lights' when there are no objects).
glm::dvec3 view_origin(const Scene& scene);

// The camera view's floor as ViewPass::draw compiles it at width x height, without OpenGL: the
// objects drawn (culled by the visible floor, or all where shadows are compiled in) and the
// variant of its one-pass floor shader (FloorStage::view_fragment, one evaluation a fragment;
// `srefl shader --realtime` prints it). Where footprints apply, draw splits the same terms into
// the irradiance pass and its footprint draws instead.
struct ViewFloor {
    DrawList drawn;
    FloorVariant variant;
};
ViewFloor view_floor(const Scene& scene, const ViewSettings& settings, int width, int height);

// The camera view's rays as ViewPass::draw compiles them (FloorStage::view_trace_fragment, drawn
// over the floor): every object and light, none culled (a reflected ray may meet the floor
// anywhere), the direct light's shadows always on where there are objects, one evaluation a ray.
ViewFloor view_trace(const Scene& scene, const ViewSettings& settings);

// The camera view's linear RGB radiance [W/(sr m^2)] at width x height, rows top-first, 3 floats
// a pixel (`render -o OUT.pfm`): drawn at K times the size (K lowered to fit
// GL_MAX_RENDERBUFFER_SIZE and 16 Mi float pixels; `rays` says what was used) and each K x K block averaged, so a pixel
// is the mean over the same K x K ray grid as ref::view_reference's: the floor point-sampled there
// (settings.filtered_edges off), the spheres' far-field early-out off (settings.sphere_cutoff 0:
// their tail is radiance too). Needs a current context.
struct LinearView {
    std::vector<float> rgb;
    int rays = 1;
};
LinearView render_view_linear(const Scene& scene, ViewSettings settings, int width, int height, int K);

class ViewPass {
public:
    // samples clamped to GL_MAX_SAMPLES; linear: float colour targets (RGBA32F), for
    // ViewSettings::linear and read_linear.
    ViewPass(int width, int height, int samples = 4, bool linear = false);
    ViewPass(const ViewPass&) = delete;
    ViewPass& operator=(const ViewPass&) = delete;

    // One frame into the pass's framebuffer (compiles the floor variant the scene needs, once).
    void draw(const Scene& scene, const ViewSettings& settings);
    std::vector<std::uint8_t> read_rgb();  // the resolved frame, rows top-first, 3 bytes a pixel
    std::vector<float> read_linear();      // the same as floats (a linear pass), 3 a pixel
    void blit_to(GLuint framebuffer, int width, int height);  // resolve into e.g. a window's (0)
    int width() const { return width_; }
    int height() const { return height_; }
    int sphere_table_fills() const { return sphere_tables_ ? sphere_tables_->fills() : 0; }  // of the current tables

    // With footprints: the last frame's floor irradiance E [W/m^2] per pixel (rows bottom-first),
    // and how many terms it drew over their footprints.
    std::vector<float> read_irradiance();
    int footprint_terms() const { return footprint_terms_; }

private:
    GLuint floor_program(const FloorVariant& variant);
    GLuint program_of(std::map<FloorVariant, GlProgram>& cache, const FloorVariant& v, FloorStage vertex, FloorStage fragment);
    // The footprint route's floor: the irradiance target filled, then the MSAA floor shaded from it;
    // false (nothing drawn) where no term is bounded: the one-pass floor then, no footprint code.
    bool draw_floor_by_footprints(const DrawList& drawn, const Scene& scene, const ViewSettings& settings,
                                  const glm::dvec3& origin, const glm::dmat4& clip, const ViewStd140& view,
                                  const FloorVariant& variant);
    void ensure_irradiance_target();
    // The variant's sphere tables, filled for the drawn lights and spheres: again only when they
    // or the variant changed since the last frame.
    void update_sphere_tables(const FloorVariant& variant, const DrawList& drawn, glm::dvec3 origin,
                              const SceneUniforms& uniforms);
    // The camera's rays over the floor (FloorStage::view_trace_fragment), one full-screen draw.
    void draw_rays(const Scene& scene, const ViewSettings& settings, glm::dvec3 origin);
    void resolve();

    int width_, height_, samples_ = 1;
    std::map<FloorVariant, GlProgram> floor_programs_;
    std::map<FloorVariant, GlProgram> irradiance_programs_, footprint_programs_;
    GlProgram shade_program_;
    GlTexture irradiance_;
    GlFramebuffer irradiance_fbo_;
    GlBuffer terms_view_ubo_, footprint_ubo_;
    int footprint_terms_ = 0;
    std::unique_ptr<SphereTables> sphere_tables_;
    FloorVariant sphere_tables_variant_;
    std::vector<double> sphere_tables_inputs_;  // what they were filled from (lights, spheres, origin)
    std::map<FloorVariant, GlProgram> trace_programs_;
    GlVertexArray vao_;
    GlBuffer view_ubo_, trace_ubo_;
    GlRenderbuffer msaa_colour_, msaa_depth_, resolved_colour_;
    GlFramebuffer msaa_fbo_, resolved_fbo_;
};

}  // namespace srefl
