#include "gl/view_pass.hpp"

#include "draw/pack_blocks.hpp"
#include "gl/gl_program.hpp"
#include "io/image_io.hpp"
#include "shader_interface.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace srefl {
namespace {

// A uniform buffer holding `bytes`.
GlBuffer uniform_buffer(const void* bytes, size_t size) {
    GlBuffer b = GlBuffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, b.get());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(size), bytes, GL_STATIC_DRAW);
    return b;
}

}  // namespace

ViewPass::ViewPass(int width, int height, int samples, bool linear)
    : width_(width), height_(height), prepared_(width, height) {
    GLint max_samples = 1;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples_ = std::max(1, std::min(samples, int(max_samples)));
    const GLenum colour = linear ? GL_RGBA32F : GL_RGBA8;

    vao_ = GlVertexArray::create();
    view_ubo_ = GlBuffer::create();
    terms_view_ubo_ = GlBuffer::create();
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
}

void ViewPass::upload(unsigned parts) {
    const ViewFrame& f = prepared_.frame();
    if (parts & kViewPartFloor) {
        const FloorVariant& variant = f.floor.variant;
        floor_uniforms_ = std::make_unique<SceneUniforms>(f.floor.drawn, f.sight.origin, f.sphere_cutoff);
        floor_light_sizes_ = f.light_sizes ? uniform_buffer(f.light_sizes->bytes.data(), f.light_sizes->bytes.size())
                                           : GlBuffer{};
        update_sphere_tables(variant, f.floor.drawn, f.sight.origin, f.sphere_cutoff, *floor_uniforms_);
        full_floor_uniforms_.reset();
        footprint_draws_.clear();
        if (!f.by_footprints) {
            floor_program_ = programs_.get(variant, FloorStage::view_vertex, FloorStage::view_fragment);
        } else {
            ensure_irradiance_target();
            full_floor_uniforms_ = std::make_unique<SceneUniforms>(f.full_floor.drawn, f.sight.origin, f.sphere_cutoff);
            full_floor_program_ =
                programs_.get(f.full_floor.variant, FloorStage::view_vertex, FloorStage::view_irradiance_fragment);
            for (const ViewFootprint& t : f.footprints)
                footprint_draws_.push_back(
                    {programs_.get(t.variant, FloorStage::footprint_vertex, FloorStage::view_irradiance_fragment),
                     std::make_unique<SceneUniforms>(t.drawn, f.sight.origin, f.sphere_cutoff),
                     uniform_buffer(t.block.bytes.data(), t.block.bytes.size()), t.corners});
        }
    }
    if (parts & kViewPartViewBlock) {
        glBindBuffer(GL_UNIFORM_BUFFER, view_ubo_.get());
        glBufferData(GL_UNIFORM_BUFFER, sizeof f.view, &f.view, GL_STATIC_DRAW);
        glBindBuffer(GL_UNIFORM_BUFFER, terms_view_ubo_.get());
        glBufferData(GL_UNIFORM_BUFFER, sizeof f.terms_view, &f.terms_view, GL_STATIC_DRAW);
    }
    if (parts & kViewPartTrace) {
        trace_uniforms_ = std::make_unique<SceneUniforms>(f.trace.drawn, f.sight.origin, f.sphere_cutoff);
        trace_light_sizes_ = f.trace_light_sizes
                                 ? uniform_buffer(f.trace_light_sizes->bytes.data(), f.trace_light_sizes->bytes.size())
                                 : GlBuffer{};
        trace_program_ = programs_.get(f.trace.variant, FloorStage::fullscreen_vertex, FloorStage::view_trace_fragment);
    }
    if (parts & kViewPartTraceBlock) {
        glBindBuffer(GL_UNIFORM_BUFFER, trace_ubo_.get());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(f.trace_block.bytes.size()), f.trace_block.bytes.data(), GL_STATIC_DRAW);
    }
}

void ViewPass::draw(const Scene& scene, const ViewSettings& settings) {
    const unsigned parts = prepared_.update(scene, settings);
    try {
        if (parts) upload(parts);
    } catch (...) {
        prepared_.reset();  // the GL objects are part old, part new: all again next frame
        throw;
    }
    const ViewFrame& f = prepared_.frame();
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.get());
    glViewport(0, 0, width_, height_);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);  // the rays' draw covers what the floor does not
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBindVertexArray(vao_.get());
    if (f.by_footprints) {
        draw_floor_by_footprints();
    } else {
        glUseProgram(floor_program_);
        floor_uniforms_->bind();
        if (floor_light_sizes_.get() != 0)
            glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(kBindingLightSizes), floor_light_sizes_.get());
        if (f.floor.variant.sphere_table > 0) sphere_tables_->bind();
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    if (!settings.reflection_only) draw_rays();
    glDisable(GL_DEPTH_TEST);
    check_gl("view pass draw");
}

void ViewPass::draw_floor_by_footprints() {
    glBindFramebuffer(GL_FRAMEBUFFER, irradiance_fbo_.get());
    glViewport(0, 0, width_, height_);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindVertexArray(vao_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
    // The full floor first (the direct light and the unbounded terms), then each bounded object
    // added over its footprint, as the map pass does (MapPass::draw_footprints). Each pixel shaded
    // once instead, a footprint drawing the full floor's terms too, would round them differently:
    // a view's floor point is interpolated over the triangle drawn (measured rel-L1 1.4e-6
    // against the full-screen route, against 1.8e-7 so).
    glUseProgram(full_floor_program_);
    full_floor_uniforms_->bind();
    if (prepared_.frame().full_floor.variant.sphere_table > 0) sphere_tables_->bind();
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, terms_view_ubo_.get());
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
    for (const FootprintDraw& d : footprint_draws_) {
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingFootprint, d.block.get());
        glUseProgram(d.program);
        d.uniforms->bind();
        glDrawArrays(GL_TRIANGLE_FAN, 0, GLsizei(d.corners));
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
}

void ViewPass::draw_rays() {
    glDisable(GL_DEPTH_TEST);
    glUseProgram(trace_program_);
    trace_uniforms_->bind();
    if (trace_light_sizes_.get() != 0)
        glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(kBindingLightSizes), trace_light_sizes_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingView, view_ubo_.get());
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingTrace, trace_ubo_.get());
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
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
                                    double sphere_cutoff, const SceneUniforms& uniforms) {
    if (variant.sphere_table == 0) return;
    // The bytes of the blocks the fill reads: the lights (their radii too), the spheres, their
    // pairs, Fresnel's factors. Positions are the origin's.
    std::vector<unsigned char> inputs;
    for (const PackedBlock& b : pack_floor_blocks(drawn, origin, sphere_cutoff))
        if (b.binding == kBindingLights || b.binding == kBindingLightSizes || b.binding == kBindingSpheres ||
            b.binding == kBindingSpherePairs || b.binding == kBindingFresnel)
            inputs.insert(inputs.end(), b.bytes.begin(), b.bytes.end());
    const bool same_variant = !(variant < sphere_tables_variant_) && !(sphere_tables_variant_ < variant);
    if (sphere_tables_ && same_variant && inputs == sphere_tables_inputs_) return;
    if (!sphere_tables_ || !same_variant) sphere_tables_ = std::make_unique<SphereTables>(variant);
    sphere_tables_->fill(uniforms);
    sphere_tables_variant_ = variant, sphere_tables_inputs_ = std::move(inputs);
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
