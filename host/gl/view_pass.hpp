// The camera's view of a scene (`srefl render`, `srefl view`): the floor lit by the lights
// directly and by the objects' reflection (the composed floor shader, FloorStage::view_*), the
// objects as mirrors, a marker at each light; tone-mapped, sRGB, multisampled. Reused by the
// window: draw() into the pass's framebuffer, then read_rgb() or blit_to() the window's.
// The frame is prepared on the host once (view/prepared_view.hpp) and its GL objects made from
// it; only a frame where something moved rebuilds, and only what depends on what moved. The
// camera and the view's geometry: view/view_geometry.hpp. Needs a current OpenGL 3.3+ core context.
#pragma once
#include "gl/gl_object.hpp"
#include "gl/program_cache.hpp"
#include "gl/scene_uniforms.hpp"
#include "gl/sphere_tables.hpp"
#include "scene.hpp"
#include "view/prepared_view.hpp"
#include "view/view_geometry.hpp"
#include "view/view_settings.hpp"

#include <GL/gl.h>
#include <cstdint>
#include <memory>
#include <vector>

namespace srefl {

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

    // One frame into the pass's framebuffer: the frame prepared for (scene, settings), rebuilt
    // where they changed since the last frame (PreparedView::update), its programs compiled once.
    void draw(const Scene& scene, const ViewSettings& settings);
    std::vector<std::uint8_t> read_rgb();  // the resolved frame, rows top-first, 3 bytes a pixel
    std::vector<float> read_linear();      // the same as floats (a linear pass), 3 a pixel
    void blit_to(GLuint framebuffer, int width, int height);  // resolve into e.g. a window's (0)
    int width() const { return width_; }
    int height() const { return height_; }
    int sphere_table_fills() const { return sphere_tables_ ? sphere_tables_->fills() : 0; }  // of the current tables
    // How often each part of the frame was rebuilt (and its GL objects made again): none in a
    // frame where nothing moved.
    const ViewRebuilds& rebuilds() const { return prepared_.rebuilds(); }

    // With footprints: the last frame's floor irradiance E [W/m^2] per pixel (rows bottom-first),
    // and how many terms it drew over their footprints.
    std::vector<float> read_irradiance();
    int footprint_terms() const { return prepared_.frame().footprint_terms; }

private:
    // The GL objects of the parts update rebuilt (ViewPart bits).
    void upload(unsigned parts);
    // The footprint route's floor: the irradiance target filled, then the MSAA floor shaded from it.
    void draw_floor_by_footprints();
    void ensure_irradiance_target();
    // The variant's sphere tables, filled for the drawn lights and spheres: again only when they
    // (their blocks' bytes) or the variant changed since they were filled.
    void update_sphere_tables(const FloorVariant& variant, const DrawList& drawn, glm::dvec3 origin,
                              double sphere_cutoff, const SceneUniforms& uniforms);
    // The camera's rays over the floor (FloorStage::view_trace_fragment), one full-screen draw.
    void draw_rays();
    void resolve();

    int width_, height_, samples_ = 1;
    PreparedView prepared_;
    ProgramCache programs_;
    // The floor: its scene blocks, its lights' radii alone (ViewFrame::light_sizes), its program.
    std::unique_ptr<SceneUniforms> floor_uniforms_;
    GlBuffer floor_light_sizes_;
    GLuint floor_program_ = 0;
    // The footprint route: the full floor's blocks and program, then one draw a bounded object.
    struct FootprintDraw {
        GLuint program;
        std::unique_ptr<SceneUniforms> uniforms;
        GlBuffer block;  // SreflFootprint
        int corners;
    };
    std::unique_ptr<SceneUniforms> full_floor_uniforms_;
    GLuint full_floor_program_ = 0;
    std::vector<FootprintDraw> footprint_draws_;
    GlProgram shade_program_;
    GlTexture irradiance_;
    GlFramebuffer irradiance_fbo_;
    std::unique_ptr<SphereTables> sphere_tables_;
    FloorVariant sphere_tables_variant_;
    std::vector<unsigned char> sphere_tables_inputs_;  // the blocks they were filled from
    // The rays: their scene blocks, the light spheres' radii alone, their program.
    std::unique_ptr<SceneUniforms> trace_uniforms_;
    GlBuffer trace_light_sizes_;
    GLuint trace_program_ = 0;
    GlVertexArray vao_;
    GlBuffer view_ubo_, terms_view_ubo_, trace_ubo_;
    GlRenderbuffer msaa_colour_, msaa_depth_, resolved_colour_;
    GlFramebuffer msaa_fbo_, resolved_fbo_;
};

}  // namespace srefl
