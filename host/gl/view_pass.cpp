#include "gl/view_pass.hpp"
#include "constants.hpp"

#include "draw/draw_list.hpp"
#include "draw/shadow_pairs.hpp"
#include "draw/footprint_terms.hpp"
#include "draw/pack_blocks.hpp"
#include "shader_interface.hpp"
#include "gl/gl_program.hpp"
#include "io/image_io.hpp"
#include "reference/camera_view.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <optional>
#include <string>

namespace srefl {
namespace {

// The floor quad reaches this far beyond the objects and lights: at 50 units the direct term of
// a light 1 unit up has fallen to 1/125000 of its peak, below one 8-bit step after tone mapping.
constexpr double kFloorMargin = 50.0;
}  // namespace

double auto_exposure(const Scene& scene) {
    double peak = 0.0;  // brightest direct irradiance on the floor: I / y^2, straight under a light
    for (const Light& l : scene.lights)
        if (l.position.y > 0.0) peak = std::max(peak, l.intensity / (l.position.y * l.position.y));
    const double radiance = scene.floor_albedo / kPi * peak;
    return radiance > 0.0 ? 2.0 / radiance : 1.0;
}

glm::dvec3 view_origin(const Scene& scene) {
    glm::dvec3 sum(0.0);
    size_t n = 0;
    for (const Object& o : scene.objects) sum += o.center, ++n;
    if (n == 0)
        for (const Light& l : scene.lights) sum += l.position, ++n;
    if (n == 0) return glm::dvec3(0.0);
    return {sum.x / double(n), 0.0, sum.z / double(n)};
}

glm::dmat4 view_clip_matrix(const Camera& camera, glm::dvec3 origin, int width, int height) {
    const glm::dvec3 eye = camera.position - origin;
    const double distance = glm::length(camera.target - camera.position);  // > 0: the scene's rule
    // The reference's frame (right = forward x +y, or +x looking straight up or down): lookAt
    // with its up gives the same right.
    const ref::CameraFrame frame = ref::camera_frame(camera, width, height);
    const glm::dvec3 forward = frame.forward, up = frame.up;
    const double reach = glm::length(eye) + 2.0 * kFloorMargin;
    const double near_plane = std::max(1e-3, 0.01 * std::min(std::max(distance, 1e-3), reach));
    return glm::perspective(glm::radians(camera.fov_deg), double(width) / double(height), near_plane,
                            reach + kFloorMargin) *
           glm::lookAt(eye, eye + forward, up);
}

std::optional<FloorGrid> visible_floor(const glm::dmat4& clip, double half) {
    constexpr int kGrid = 129;
    const double step = 2.0 * half / (kGrid - 1);
    double x0 = INFINITY, z0 = INFINITY, x1 = -INFINITY, z1 = -INFINITY;
    int inside = 0;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const double x = -half + i * step, z = -half + j * step;
            const glm::dvec4 p = clip * glm::dvec4(x, 0.0, z, 1.0);
            if (!(p.w > 0.0) || std::abs(p.x) > p.w || std::abs(p.y) > p.w || std::abs(p.z) > p.w) continue;
            ++inside;
            x0 = std::min(x0, x), z0 = std::min(z0, z), x1 = std::max(x1, x), z1 = std::max(z1, z);
        }
    if (inside < 16) return std::nullopt;
    // 1024 x 1024 "pixels": cull's margin is one pixel, a 1/1024 of the box.
    return FloorGrid{x0 - step, z0 - step, x1 + step, z1 + step, 1024, 1024};
}

double view_floor_half(const Scene& scene, glm::dvec3 origin) {
    double extent = 0.0;  // the floor quad: kFloorMargin beyond every object and light
    for (const Object& o : scene.objects) extent = std::max(extent, glm::length(o.center - origin) + o.radius);
    for (const Light& l : scene.lights) extent = std::max(extent, glm::length(l.position - origin));
    return extent + kFloorMargin;
}

bool view_splits_footprints(const Scene& scene, int width, int height) {
    const glm::dvec3 origin = view_origin(scene);
    const glm::dmat4 clip(glm::mat4(view_clip_matrix(scene.camera, origin, width, height)));
    return view_footprint_aspect(clip, double(float(view_floor_half(scene, origin))), width, height) >
           kFootprintStripAspect / 1.25;
}

double view_footprint_aspect(const glm::dmat4& clip, double half, int width, int height) {
    const glm::dmat4 unclip = glm::inverse(clip);
    // The floor point the ray through window point (x, y) meets; nullopt where it meets none.
    auto hit = [&](double x, double y) -> std::optional<glm::dvec3> {
        const double cx = 2.0 * x / width - 1.0, cy = 2.0 * y / height - 1.0;
        const glm::dvec4 n = unclip * glm::dvec4(cx, cy, -1.0, 1.0), f = unclip * glm::dvec4(cx, cy, 1.0, 1.0);
        const glm::dvec3 p0 = glm::dvec3(n) / n.w, p1 = glm::dvec3(f) / f.w;
        if (!(p0.y > 0.0 && p1.y < 0.0)) return std::nullopt;
        return p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
    };
    constexpr int kGrid = 65;
    constexpr double e = 1e-3;
    double worst = 0.0;
    for (int j = 0; j < kGrid; ++j)
        for (int i = 0; i < kGrid; ++i) {
            const double x = double(width) * i / (kGrid - 1), y = double(height) * j / (kGrid - 1);
            const auto c = hit(x, y);
            if (!c || std::abs(c->x) > half || std::abs(c->z) > half) continue;
            const auto xm = hit(x - e, y), xp = hit(x + e, y), ym = hit(x, y - e), yp = hit(x, y + e);
            if (!xm || !xp || !ym || !yp) {
                worst = INFINITY;  // a pixel across the horizon
                continue;
            }
            const glm::dvec3 Fx = (*xp - *xm) / (2.0 * e), Fy = (*yp - *ym) / (2.0 * e);
            const double longer2 = std::max(glm::dot(Fx, Fx), glm::dot(Fy, Fy));
            const double area = glm::length(glm::cross(Fx, Fy));
            worst = std::max(worst, area > 0.0 ? longer2 / area : INFINITY);
        }
    return worst;
}

ViewPass::ViewPass(int width, int height, int samples, bool linear) : width_(width), height_(height) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = std::max(1, std::min(samples, int(max_samples)));
    const GLenum colour = linear ? GL_RGBA32F : GL_RGBA8;

    vao_ = GlVertexArray::create();
    view_ubo_ = GlBuffer::create();
    trace_ubo_ = GlBuffer::create();

    msaa_colour_ = GlRenderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour_.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, colour, width, height);
    msaa_depth_ = GlRenderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth_.get());
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width, height);
    msaa_fbo_ = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth_.get());
    const bool msaa_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;

    resolved_colour_ = GlRenderbuffer::create();
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_colour_.get());
    glRenderbufferStorage(GL_RENDERBUFFER, colour, width, height);
    resolved_fbo_ = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.get());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_colour_.get());
    const bool resolved_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (!msaa_ok || !resolved_ok)
        throw GlError("the view's framebuffers (" + std::to_string(width) + "x" + std::to_string(height) + ", " +
                      std::to_string(samples_) + " samples) are not complete");
    check_gl("view pass set-up");
}

GLuint ViewPass::floor_program(const FloorVariant& v) {
    auto it = floor_programs_.find(v);
    if (it != floor_programs_.end()) return it->second.get();
    GlProgram program = link_program(compose_floor_shader(v, FloorStage::view_vertex, Target::gl330),
                                     compose_floor_shader(v, FloorStage::view_fragment, Target::gl330));
    SceneUniforms::bind_blocks(program.get());
    bind_uniform_block(program.get(), kBlockView, kBindingView);
    if (v.sphere_table > 0) SphereTables::bind_sampler(program.get());
    return floor_programs_.emplace(v, std::move(program)).first->second.get();
}

GLuint ViewPass::program_of(std::map<FloorVariant, GlProgram>& cache, const FloorVariant& v, FloorStage vertex,
                            FloorStage fragment) {
    auto it = cache.find(v);
    if (it != cache.end()) return it->second.get();
    GlProgram program = link_program(compose_floor_shader(v, vertex, Target::gl330), compose_floor_shader(v, fragment, Target::gl330));
    SceneUniforms::bind_blocks(program.get());
    bind_uniform_block(program.get(), kBlockView, kBindingView);
    bind_uniform_block(program.get(), kBlockFootprint, kBindingFootprint);
    if (v.sphere_table > 0) SphereTables::bind_sampler(program.get());
    return cache.emplace(v, std::move(program)).first->second.get();
}

void ViewPass::ensure_irradiance_target() {
    if (irradiance_.get()) return;
    irradiance_ = GlTexture::create();
    glBindTexture(GL_TEXTURE_2D, irradiance_.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width_, height_, 0, GL_RED, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    irradiance_fbo_ = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, irradiance_fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, irradiance_.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("the view's irradiance target (GL_R32F) is not complete");
    shade_program_ = link_program(compose_shader("", "view/floor.vert.glsl", Target::gl330),
                                  compose_shader("", "view/floor_shade.frag.glsl", Target::gl330));
    bind_uniform_block(shade_program_.get(), kBlockView, kBindingView);
    glUseProgram(shade_program_.get());
    glUniform1i(glGetUniformLocation(shade_program_.get(), "srefl_view_irradiance"), 0);
    terms_view_ubo_ = GlBuffer::create();
    footprint_ubo_ = GlBuffer::create();
}

namespace {

// The floor length of one pixel at floor point F, seen from eye: |F - eye| times the pixel's
// angle, stretched by 1/sin(elevation) = |F - eye|/eye.y along the view ray (the longest way).
double pixel_floor_size(glm::dvec2 F, const Camera& camera, int height) {
    const double pixel_angle = 2.0 * std::tan(glm::radians(camera.fov_deg) / 2.0) / height;
    const glm::dvec3 d = glm::dvec3(F.x, 0.0, F.y) - camera.position;
    return glm::dot(d, d) * pixel_angle / std::max(camera.position.y, 1e-9);
}

}  // namespace

bool ViewPass::draw_floor_by_footprints(const DrawList& drawn, const Scene& scene, const ViewSettings& settings,
                                        const glm::dvec3& origin, const glm::dmat4& clip, const ViewStd140& view,
                                        const FloorVariant& variant) {
    // The margin: the footprint's largest pixel on the floor (at a corner: |F - eye|^2 is convex).
    const FootprintMargin margin = [&](const std::vector<glm::dvec2>& tight) {
        double m = 0.0;
        for (glm::dvec2 c : tight) m = std::max(m, pixel_floor_size(c, scene.camera, height_));
        return settings.footprint_margin_pixels * m;
    };
    const FootprintSplit split = split_footprints(drawn, settings.method, margin);
    footprint_terms_ = int(split.terms.size());
    if (split.terms.empty() && settings.footprint_margin_pixels >= 0.0) return false;  // the one-pass floor
    ensure_irradiance_target();

    glBindFramebuffer(GL_FRAMEBUFFER, irradiance_fbo_.get());
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindVertexArray(vao_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
    // The full floor first (the direct light and the unbounded terms), then each bounded object
    // added over its footprint. Unlike the map pass (MapPass::draw_by_footprints: each pixel
    // shaded once, the footprint's draw with the full floor's terms), the direct light stays the
    // floor quad's: a view's floor point is interpolated over the triangle drawn, so a footprint
    // that drew the direct light too would round it differently (measured rel-L1 1.4e-6 against
    // the full-screen route, against 1.8e-7 so).
    {
        const SceneUniforms uniforms(split.full_floor, origin, settings.sphere_cutoff);
        // The exact spheres are never bounded: the full floor keeps all of the drawn list's, in
        // its order, so the tables filled for it (update_sphere_tables) serve.
        FloorVariant full = variant_of(split.full_floor, settings.method, 1);
        full.sphere_table = full.spheres > 0 ? variant.sphere_table : 0;
        glUseProgram(program_of(irradiance_programs_, full, FloorStage::view_vertex, FloorStage::view_irradiance_fragment));
        uniforms.bind();
        if (full.sphere_table > 0) sphere_tables_->bind();
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    ViewStd140 terms_view = view;
    terms_view.shading[2] = 0.0f;  // the object alone: no direct light
    glBindBuffer(GL_UNIFORM_BUFFER, terms_view_ubo_.get());
    glBufferData(GL_UNIFORM_BUFFER, sizeof terms_view, &terms_view, GL_STREAM_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, terms_view_ubo_.get());
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
    for (const FootprintTerm& t : split.terms) {
        const SceneUniforms alone(t.drawn, origin, settings.sphere_cutoff);
        const PackedBlock block = pack_footprint_block(t.corners, clip, origin);
        glBindBuffer(GL_UNIFORM_BUFFER, footprint_ubo_.get());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.bytes.size()), block.bytes.data(), GL_STREAM_DRAW);
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingFootprint, footprint_ubo_.get());
        glUseProgram(program_of(footprint_programs_, variant_of(t.drawn, settings.method, 1), FloorStage::footprint_vertex,
                                FloorStage::view_irradiance_fragment));
        alone.bind();
        glDrawArrays(GL_TRIANGLE_FAN, 0, GLsizei(t.corners.size()));
    }
    glDisable(GL_BLEND);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());

    // The multisampled frame: the floor shaded from the irradiance at each pixel's center, the
    // value the one-pass floor computes there (its fragments run once a pixel, at the center).
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
    glViewport(0, 0, width_, height_);
    glEnable(GL_DEPTH_TEST);
    glUseProgram(shade_program_.get());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, irradiance_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    return true;
}

std::vector<float> ViewPass::read_irradiance() {
    std::vector<float> E(size_t(width_) * height_, 0.0f);
    if (!irradiance_fbo_.get()) return E;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, irradiance_fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, E.data());
    check_gl("view pass irradiance read-back");
    return E;
}

void ViewPass::update_sphere_tables(const FloorVariant& variant, const DrawList& drawn, glm::dvec3 origin,
                                    const SceneUniforms& uniforms) {
    if (variant.sphere_table == 0) return;
    std::vector<double> inputs{origin.x, origin.z};
    for (const Light& l : drawn.lights) inputs.insert(inputs.end(), {l.position.x, l.position.y, l.position.z, l.intensity});
    for (const Object& o : drawn.spheres)
        inputs.insert(inputs.end(), {o.center.x, o.center.y, o.center.z, o.radius, o.reflectance});
    const bool same_variant = !(variant < sphere_tables_variant_) && !(sphere_tables_variant_ < variant);
    if (sphere_tables_ && same_variant && inputs == sphere_tables_inputs_) return;
    if (!sphere_tables_ || !same_variant) sphere_tables_ = std::make_unique<SphereTables>(variant);
    sphere_tables_->fill(uniforms);
    sphere_tables_variant_ = variant, sphere_tables_inputs_ = std::move(inputs);
}

ViewFloor view_trace(const Scene& scene, const ViewSettings& settings) {
    DrawListOptions options;
    options.method = settings.method == Method::splat ? Method::exact : settings.method;
    options.cull = false;
    options.every_light = true;
    ViewFloor f{make_draw_list(scene, options), {}};
    f.variant = variant_of(f.drawn, options.method, 1);
    f.variant.direct_shadows = !scene.objects.empty();
    return f;
}

ViewFloor view_floor(const Scene& scene, const ViewSettings& settings, int width, int height) {
    const glm::dvec3 origin = view_origin(scene);
    const glm::mat4 clip(view_clip_matrix(scene.camera, origin, width, height));

    // The reflection: only the objects whose reflection reaches the floor where the camera sees
    // it (the floor pass's culling, with the visible floor as extent); the direct light: every light.
    const float half = float(view_floor_half(scene, origin));
    std::optional<FloorGrid> seen = visible_floor(glm::dmat4(clip), half);
    if (seen) seen->x0 += origin.x, seen->x1 += origin.x, seen->z0 += origin.z, seen->z1 += origin.z;
    // The direct light's shadows: compiled in where some object may stand between a light and
    // the floor the camera sees (draw/shadow_pairs.hpp); then every object is drawn, as a blocker
    // need not reflect onto the floor (its reflection terms are 0 where culling would drop it).
    const bool shadows = settings.shadows && !settings.reflection_only &&
                         (seen ? scene_may_shadow_floor(scene, seen->x0, seen->z0, seen->x1, seen->z1)
                               : scene_may_shadow_floor(scene, origin.x - half, origin.z - half, origin.x + half,
                                                        origin.z + half));
    DrawListOptions options;
    options.method = settings.method;
    options.extent = seen ? &*seen : nullptr;
    options.every_light = true;
    options.cull = !shadows;
    ViewFloor f{make_draw_list(scene, options), {}};
    FloorVariant& variant = f.variant;
    variant = variant_of(f.drawn, settings.method, 1);
    variant.filtered_edges = settings.filtered_edges;
    variant.footprint_strips = settings.filtered_edges && view_splits_footprints(scene, width, height);
    variant.view_samples = std::max(1, settings.shading_samples);
    variant.direct_shadows = shadows;
    if (settings.method != Method::paper && variant.spheres > 0)
        variant.sphere_table = settings.sphere_table > 0 ? settings.sphere_table
                               : variant.sized_lights    ? settings.sized_sphere_table
                                                         : 0;
    return f;
}

void ViewPass::draw(const Scene& scene, const ViewSettings& settings) {
    const glm::dvec3 origin = view_origin(scene);
    const glm::mat4 clip(view_clip_matrix(scene.camera, origin, width_, height_));
    const float half = float(view_floor_half(scene, origin));
    const ViewFloor seen_floor = view_floor(scene, settings, width_, height_);
    const DrawList& drawn = seen_floor.drawn;
    const FloorVariant& variant = seen_floor.variant;
    const bool shadows = variant.direct_shadows;
    const SceneUniforms uniforms(drawn, origin, settings.sphere_cutoff);
    // The lights' radii where only the shadows read them (the scene blocks hold them where discs,
    // polygons, spheres or cylinders do).
    GlBuffer light_sizes;
    if (shadows && variant.sized_lights && variant.circles == 0 && variant.polygons == 0 && variant.spheres == 0 &&
        variant.cylinders == 0) {
        const PackedBlock sizes = pack_light_sizes_block(drawn);
        light_sizes = GlBuffer::create();
        glBindBuffer(GL_UNIFORM_BUFFER, light_sizes.get());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(sizes.bytes.size()), sizes.bytes.data(), GL_STREAM_DRAW);
    }
    update_sphere_tables(variant, drawn, origin, uniforms);
    const double exposure = settings.exposure > 0.0 ? settings.exposure : auto_exposure(scene);
    ViewStd140 block{};
    std::copy(glm::value_ptr(clip), glm::value_ptr(clip) + 16, block.clip);
    const float floor[4] = {-half, -half, half, half};
    std::copy(floor, floor + 4, block.floor);
    block.shading[0] = float(scene.floor_albedo);
    block.shading[1] = float(exposure);
    block.shading[2] = settings.reflection_only ? 0.0f : 1.0f;
    block.shading[3] = settings.linear ? 1.0f : 0.0f;
    glBindBuffer(GL_UNIFORM_BUFFER, view_ubo_.get());
    glBufferData(GL_UNIFORM_BUFFER, sizeof block, &block, GL_STREAM_DRAW);

    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
    glViewport(0, 0, width_, height_);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);  // the rays' draw covers what the floor does not
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBindVertexArray(vao_.get());

    footprint_terms_ = 0;
    // The footprint route (issue 15) where footprints_apply; else the one-pass floor.
    const bool by_footprints = settings.footprints && footprints_apply(variant);
    if (!by_footprints || !draw_floor_by_footprints(drawn, scene, settings, origin, glm::dmat4(clip), block, variant)) {
        glUseProgram(floor_program(variant));
        uniforms.bind();
        if (light_sizes.get() != 0) glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(kBindingLightSizes), light_sizes.get());
        if (variant.sphere_table > 0) sphere_tables_->bind();
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }

    if (!settings.reflection_only) draw_rays(scene, settings, origin);
    glDisable(GL_DEPTH_TEST);
    check_gl("view pass draw");
}

void ViewPass::draw_rays(const Scene& scene, const ViewSettings& settings, glm::dvec3 origin) {
    const ViewFloor rays = view_trace(scene, settings);
    const SceneUniforms uniforms(rays.drawn, origin, settings.sphere_cutoff);
    GlBuffer light_sizes;  // the light spheres' radii where no object's block holds them (cones' does not)
    const FloorVariant& v = rays.variant;
    if (v.sized_lights && v.circles == 0 && v.polygons == 0 && v.spheres == 0 && v.cylinders == 0) {
        const PackedBlock sizes = pack_light_sizes_block(rays.drawn);
        light_sizes = GlBuffer::create();
        glBindBuffer(GL_UNIFORM_BUFFER, light_sizes.get());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(sizes.bytes.size()), sizes.bytes.data(), GL_STREAM_DRAW);
    }
    const PackedBlock trace = pack_trace_block(scene, origin, width_, height_);
    glBindBuffer(GL_UNIFORM_BUFFER, trace_ubo_.get());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(trace.bytes.size()), trace.bytes.data(), GL_STREAM_DRAW);

    auto it = trace_programs_.find(rays.variant);
    if (it == trace_programs_.end()) {
        GlProgram program = link_program(compose_floor_shader(rays.variant, FloorStage::fullscreen_vertex, Target::gl330),
                                         compose_floor_shader(rays.variant, FloorStage::view_trace_fragment, Target::gl330));
        SceneUniforms::bind_blocks(program.get());
        bind_uniform_block(program.get(), kBlockView, kBindingView);
        bind_uniform_block(program.get(), kBlockTrace, kBindingTrace);
        it = trace_programs_.emplace(rays.variant, std::move(program)).first;
    }
    glDisable(GL_DEPTH_TEST);
    glUseProgram(it->second.get());
    uniforms.bind();
    if (light_sizes.get() != 0) glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(kBindingLightSizes), light_sizes.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingTrace, trace_ubo_.get());
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

std::vector<float> ViewPass::read_linear() {
    resolve();
    std::vector<float> rgba(size_t(width_) * height_ * 4), rgb(size_t(width_) * height_ * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
    check_gl("view pass linear read-back");
    for (int y = 0; y < height_; ++y)  // GL's row 0 is the bottom
        for (int x = 0; x < width_; ++x)
            for (int ch = 0; ch < 3; ++ch)
                rgb[(size_t(height_ - 1 - y) * width_ + x) * 3 + ch] = rgba[(size_t(y) * width_ + x) * 4 + ch];
    return rgb;
}

LinearView render_view_linear(const Scene& scene, ViewSettings settings, int width, int height, int K) {
    GLint max_side = 4096;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_side);
    // At most kMaxLinearPixels in the float picture (16 bytes each, twice, and its read-back).
    constexpr double kMaxLinearPixels = 16.0 * 1024 * 1024;
    LinearView out;
    const int by_memory = int(std::sqrt(kMaxLinearPixels / (double(width) * double(height))));
    out.rays = std::max(1, std::min({K, int(max_side) / std::max(width, height), by_memory}));
    K = out.rays;
    settings.linear = true;
    settings.sphere_cutoff = 0.0;
    // The floor point-sampled at the rays' points, as the reference: its filtered edges are an area
    // mean over each sub-pixel, another estimate of the pixel's mean (6e-3 rel-L1 from the K x K
    // mean of the paper's disc seen from below at 3 x 3, against 9e-6 point-sampled).
    settings.filtered_edges = false;
    ViewPass pass(width * K, height * K, 1, true);
    pass.draw(scene, settings);
    const std::vector<float> fine = pass.read_linear();
    out.rgb.assign(size_t(width) * height * 3, 0.0f);
    const size_t fine_width = size_t(width) * K;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i)
            for (int c = 0; c < 3; ++c) {
                double sum = 0.0;
                for (int b = 0; b < K; ++b)
                    for (int a = 0; a < K; ++a) sum += fine[((size_t(j) * K + b) * fine_width + size_t(i) * K + a) * 3 + c];
                out.rgb[(size_t(j) * width + i) * 3 + c] = float(sum / double(K * K));
            }
    return out;
}

void ViewPass::resolve() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_.get());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void ViewPass::blit_to(GLuint framebuffer, int width, int height) {
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    check_gl("view pass blit");
}

std::vector<std::uint8_t> ViewPass::read_rgb() {
    resolve();
    std::vector<std::uint8_t> rgba(size_t(width_) * height_ * 4), rgb(size_t(width_) * height_ * 3);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    check_gl("view pass read-back");
    for (int y = 0; y < height_; ++y)  // GL's row 0 is the bottom; the PNG's the top
        for (int x = 0; x < width_; ++x)
            for (int ch = 0; ch < 3; ++ch)
                rgb[(size_t(height_ - 1 - y) * width_ + x) * 3 + ch] = rgba[(size_t(y) * width_ + x) * 4 + ch];
    return rgb;
}

}  // namespace srefl
