// The shader interface has one source, host/shader_interface.hpp; this test fails where the GLSL
// disagrees with it. Every variant kind of the floor shader (each method, lights, circles with
// and without horizontal ones, spheres; the map pass and the camera view) is composed, compiled
// with the bindings written in the GLSL (the vk450 prologue, layout(binding = ...), which GL 4.2+
// compiles too), and the program's own introspection -- each block's binding, data size and
// member offsets, as the GLSL compiler laid them out under std140 -- is compared with the C++
// layout, and with the size of the bytes pack_floor_blocks makes for the same counts.
#include "../support/gl_fixture.hpp"
#include "draw/pack_blocks.hpp"
#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"
#include "shader_interface.hpp"
#include "scene_file.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cstdio>
#include <string>

namespace {

// The vk450 text with the one Vulkan-only builtin swapped: GLSL 4.50 for GL.
std::string for_gl45(std::string s) {
    const std::string vk = "#define SREFL_HOST_VERTEX_ID gl_VertexIndex";
    const size_t at = s.find(vk);
    if (at != std::string::npos) s.replace(at, vk.size(), "#define SREFL_HOST_VERTEX_ID gl_VertexID");
    return s;
}

srefl::DrawList draw_list_of(const srefl::BlockCounts& c, int lights_drawn) {
    srefl::DrawList d;
    for (int k = 0; k < lights_drawn; ++k) d.lights.push_back({{0.3 * k, 5.0, 0.2}, 10.0, c.sized_lights ? 0.1 : 0.0});
    for (int k = 0; k < c.circles; ++k) {
        srefl::Object o;
        o.type = srefl::ObjectType::circle;
        o.center = {1.0 * k, 2.0, 0.0};
        o.radius = 0.5;
        o.normal = k < c.horizontal_circles ? glm::dvec3(0, -1, 0) : glm::normalize(glm::dvec3(0.3, -1, 0));
        o.reflectance = 0.9;
        d.circles.push_back(o);
    }
    d.horizontal_circles = c.horizontal_circles;
    for (int k = 0; k < c.spheres; ++k) {
        srefl::Object o;
        o.type = srefl::ObjectType::sphere;
        o.center = {-1.0 * k, 2.0, 1.0};
        o.radius = 0.4;
        o.reflectance = 0.8;
        d.spheres.push_back(o);
    }
    for (int k = 0; k < c.polygons; ++k) {
        srefl::Object o;
        o.type = srefl::ObjectType::polygon;
        o.vertices = {{1.0 * k, 2.0, 0.0}, {1.0 * k + 0.5, 2.0, 0.0}, {1.0 * k + 0.5, 2.1, 0.5}};
        o.center = (o.vertices[0] + o.vertices[1] + o.vertices[2]) / 3.0;
        o.normal = glm::normalize(glm::cross(o.vertices[1] - o.vertices[0], o.vertices[2] - o.vertices[0]));
        o.radius = 0.6;
        o.reflectance = 0.9;
        d.polygons.push_back(o);
    }
    d.polygon_patches = c.polygon_patches && c.polygons > 0;
    for (int k = 0; k < c.cylinders; ++k) {
        srefl::Object o;
        o.type = srefl::ObjectType::cylinder;
        o.center = {-1.0 * k, 2.0, -1.0};
        o.axis = {1.0, 0.0, 0.0};
        o.radius = 0.3;
        o.height = 1.0;
        o.reflectance = 0.7;
        d.cylinders.push_back(o);
    }
    return d;
}

// Fails the test where the program's block disagrees with the layout.
void expect_block(GLuint program, const srefl::BlockLayout& b, const std::string& what) {
    SCOPED_TRACE(what + ", block " + b.name);
    const GLuint index = glGetUniformBlockIndex(program, b.name);
    ASSERT_NE(index, GL_INVALID_INDEX) << "the GLSL declares no active block " << b.name;
    GLint binding = -1, size = -1;
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_BINDING, &binding);
    glGetActiveUniformBlockiv(program, index, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    EXPECT_EQ(binding, b.binding);
    EXPECT_EQ(size, GLint(b.size));
    for (const srefl::MemberLayout& m : b.members) {
        const char* name = m.name;
        GLuint member = GL_INVALID_INDEX;
        glGetUniformIndices(program, 1, &name, &member);
        ASSERT_NE(member, GL_INVALID_INDEX) << "no member " << m.name;
        GLint offset = -1, block = -1;
        glGetActiveUniformsiv(program, 1, &member, GL_UNIFORM_OFFSET, &offset);
        glGetActiveUniformsiv(program, 1, &member, GL_UNIFORM_BLOCK_INDEX, &block);
        EXPECT_EQ(offset, GLint(m.offset)) << m.name;
        EXPECT_EQ(block, GLint(index)) << m.name;
    }
}

TEST(ShaderInterface_GL, EveryVariantMatchesTheHeader) {
    SREFL_REQUIRE_CONTEXT();
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 42) GTEST_SKIP() << "layout(binding) needs GL 4.2; this context is " << major << "." << minor;

    int programs = 0;
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper})
        for (int lights : {0, 1, 3})
            for (int circles : {0, 1, 3})
                for (int horizontal = 0; horizontal <= circles; ++horizontal)
                    for (int spheres : {0, 2})
                        for (bool view : {false, true})
                        for (bool sized : {false, true}) {
                            if ((view || sized) && lights == 0) continue;
                            const srefl::DrawList drawn = draw_list_of({1, circles, horizontal, spheres, sized}, lights);
                            const srefl::FloorVariant v = srefl::variant_of(drawn, method, view ? 1 : 4);
                            const srefl::BlockCounts counts = srefl::block_counts(drawn);
                            ASSERT_EQ(counts.lights, v.lights);  // the variant's defines and the layouts' counts
                            ASSERT_EQ(counts.horizontal_circles, v.horizontal_circles);
                            char what[160];
                            std::snprintf(what, sizeof what, "%s, %d lights%s, %d circles (%d horizontal), %d spheres, %s",
                                          srefl::to_string(method), lights, sized ? " with a size" : "", circles,
                                          horizontal, spheres, view ? "view" : "map");
                            using srefl::FloorStage;
                            const srefl::GlProgram owned = srefl::link_program(
                                for_gl45(srefl::compose_floor_shader(
                                    v, view ? FloorStage::view_vertex : FloorStage::fullscreen_vertex, srefl::Target::vk450)),
                                for_gl45(srefl::compose_floor_shader(
                                    v, view ? FloorStage::view_fragment : FloorStage::map_fragment, srefl::Target::vk450)));
                            const GLuint program = owned.get();
                            const std::vector<srefl::BlockLayout> layouts = srefl::floor_block_layouts(counts);
                            const std::vector<srefl::PackedBlock> packed = srefl::pack_floor_blocks(drawn, {0.5, 0, 0.5});
                            ASSERT_EQ(packed.size(), layouts.size()) << what;
                            for (size_t k = 0; k < layouts.size(); ++k) {
                                expect_block(program, layouts[k], what);
                                EXPECT_EQ(packed[k].binding, layouts[k].binding) << what;
                                EXPECT_STREQ(packed[k].name, layouts[k].name) << what;
                                EXPECT_EQ(packed[k].bytes.size(), layouts[k].size) << what << ", " << layouts[k].name;
                            }
                            expect_block(program, view ? srefl::view_block_layout() : srefl::grid_block_layout(), what);
                            GLint active = 0;  // no block the header does not know
                            glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCKS, &active);
                            EXPECT_EQ(size_t(active), layouts.size() + 1) << what;
                            ++programs;
                        }
    // Polygons (with and without their pairs) and cylinders, beside a horizontal circle.
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper})
        for (int lights : {0, 1, 3})
            for (const auto& pc : {std::pair<int, int>{2, 0}, {0, 2}, {1, 1}})
                for (bool view : {false, true}) {
                    if (view && lights == 0) continue;
                    srefl::BlockCounts want{1, 1, 1, 0, pc.first, method == srefl::Method::paper, pc.second};
                    const srefl::DrawList drawn = draw_list_of(want, lights);
                    const srefl::FloorVariant v = srefl::variant_of(drawn, method, view ? 1 : 4);
                    const srefl::BlockCounts counts = srefl::block_counts(drawn);
                    ASSERT_EQ(counts.polygons, v.polygons);
                    ASSERT_EQ(counts.polygon_patches, v.polygon_patches);
                    ASSERT_EQ(counts.cylinders, v.cylinders);
                    char what[160];
                    std::snprintf(what, sizeof what, "%s, %d lights, %d polygons, %d cylinders, %s",
                                  srefl::to_string(method), lights, pc.first, pc.second, view ? "view" : "map");
                    using srefl::FloorStage;
                    const srefl::GlProgram owned = srefl::link_program(
                        for_gl45(srefl::compose_floor_shader(
                            v, view ? FloorStage::view_vertex : FloorStage::fullscreen_vertex, srefl::Target::vk450)),
                        for_gl45(srefl::compose_floor_shader(
                            v, view ? FloorStage::view_fragment : FloorStage::map_fragment, srefl::Target::vk450)));
                    const GLuint program = owned.get();
                    const std::vector<srefl::BlockLayout> layouts = srefl::floor_block_layouts(counts);
                    const std::vector<srefl::PackedBlock> packed = srefl::pack_floor_blocks(drawn, {0.5, 0, 0.5});
                    ASSERT_EQ(packed.size(), layouts.size()) << what;
                    for (size_t k = 0; k < layouts.size(); ++k) {
                        expect_block(program, layouts[k], what);
                        EXPECT_EQ(packed[k].binding, layouts[k].binding) << what;
                        EXPECT_STREQ(packed[k].name, layouts[k].name) << what;
                        EXPECT_EQ(packed[k].bytes.size(), layouts[k].size) << what << ", " << layouts[k].name;
                    }
                    GLint active = 0;
                    glGetProgramiv(program, GL_ACTIVE_UNIFORM_BLOCKS, &active);
                    EXPECT_EQ(size_t(active), layouts.size() + 1) << what;
                    ++programs;
                }
    // Objects that block each other: SreflOcclusion (binding 12) beside the kinds' blocks, on the
    // scenes of tests/scenes/occlusion with every pair compiled in (every blocker kind there is).
    for (const char* name : {"sphere_under_disc_beam", "two_spheres_lit_from_between", "disc_partly_behind_sphere",
                             "polygon_over_cylinder"})
        for (bool view : {false, true}) {
            const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/occlusion/" + name + ".json");
            srefl::DrawListOptions o;
            o.occlusion_pairs = srefl::OcclusionPairs::every;
            const srefl::DrawList drawn = srefl::make_draw_list(scene, o);
            const srefl::FloorVariant v = srefl::variant_of(drawn, srefl::Method::exact, view ? 1 : 4);
            const srefl::BlockCounts counts = srefl::block_counts(drawn);
            ASSERT_GT(counts.occlusion_terms, 0) << name;
            ASSERT_EQ(counts.occlusion_terms, v.lights * v.occlusion_mirrors) << name;
            using srefl::FloorStage;
            const srefl::GlProgram owned = srefl::link_program(
                for_gl45(srefl::compose_floor_shader(v, view ? FloorStage::view_vertex : FloorStage::fullscreen_vertex,
                                                     srefl::Target::vk450)),
                for_gl45(srefl::compose_floor_shader(v, view ? FloorStage::view_fragment : FloorStage::map_fragment,
                                                     srefl::Target::vk450)));
            const std::vector<srefl::BlockLayout> layouts = srefl::floor_block_layouts(counts);
            const std::vector<srefl::PackedBlock> packed = srefl::pack_floor_blocks(drawn, {0.5, 0, 0.5});
            ASSERT_EQ(packed.size(), layouts.size()) << name;
            for (size_t k = 0; k < layouts.size(); ++k) {
                expect_block(owned.get(), layouts[k], name);
                EXPECT_EQ(packed[k].binding, layouts[k].binding) << name;
                EXPECT_EQ(packed[k].bytes.size(), layouts[k].size) << name << ", " << layouts[k].name;
            }
            ++programs;
        }
    std::printf("%d programs checked against host/shader_interface.hpp\n", programs);
}

// The brute force's compute passes: SreflSplatPair's binding and layout, and the storage
// buffers' bindings, as compiled from glsl/splat/ with the host's prologue.
TEST(ShaderInterface_GL, SplatBlocksMatchTheHeader) {
    SREFL_REQUIRE_CONTEXT();
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 43) GTEST_SKIP() << "compute shaders need GL 4.3; this context is " << major << "." << minor;
    auto compose = [](const char* file, bool sized_light = false) {
        return srefl::compose_compute_shader(file, 64, srefl::ComputeTarget::gl430, sized_light);
    };
    const srefl::GlProgram photons_program = srefl::link_compute_program(compose("splat/photons.comp.glsl"));
    const GLuint photons = photons_program.get();
    expect_block(photons, srefl::splat_pair_block_layout(), "photons.comp.glsl");
    auto buffer_binding = [](GLuint program, const char* name) {
        const GLuint index = glGetProgramResourceIndex(program, GL_SHADER_STORAGE_BLOCK, name);
        if (index == GL_INVALID_INDEX) return -1;
        const GLenum property = GL_BUFFER_BINDING;
        GLint binding = -1;
        glGetProgramResourceiv(program, GL_SHADER_STORAGE_BLOCK, index, 1, &property, 1, nullptr, &binding);
        return binding;
    };
    EXPECT_EQ(buffer_binding(photons, "SreflSplatCounts"), srefl::kBindingSplatCounts);
    // The lights with a size: the same kernel from the light's surface, the same block and buffer.
    const srefl::GlProgram sized_program = srefl::link_compute_program(compose("splat/photons.comp.glsl", true));
    expect_block(sized_program.get(), srefl::splat_pair_block_layout(), "photons.comp.glsl, a light with a size");
    EXPECT_EQ(buffer_binding(sized_program.get(), "SreflSplatCounts"), srefl::kBindingSplatCounts);
    const srefl::GlProgram resolve_program = srefl::link_compute_program(compose("splat/resolve.comp.glsl"));
    const GLuint resolve = resolve_program.get();
    expect_block(resolve, srefl::splat_resolve_block_layout(), "resolve.comp.glsl");
    EXPECT_EQ(buffer_binding(resolve, "SreflSplatCounts"), srefl::kBindingSplatCounts);
    EXPECT_EQ(buffer_binding(resolve, "SreflSplatMap"), srefl::kBindingSplatMap);
}

}  // namespace

namespace {

// The camera view's rays: SreflView and SreflTrace as the GLSL compiler lays them out (a scene of
// one point light and no object: SreflLights besides).
TEST(ShaderInterface_GL, TraceBlocksMatchTheHeader) {
    SREFL_REQUIRE_CONTEXT();
    srefl::FloorVariant v;
    v.subsamples = 1;
    const srefl::GlProgram program = srefl::link_program(
        for_gl45(srefl::compose_floor_shader(v, srefl::FloorStage::fullscreen_vertex, srefl::Target::vk450)),
        for_gl45(srefl::compose_floor_shader(v, srefl::FloorStage::view_trace_fragment, srefl::Target::vk450)));
    expect_block(program.get(), srefl::trace_block_layout(), "trace");
    expect_block(program.get(), srefl::view_block_layout(), "trace");
    GLint active = 0;
    glGetProgramiv(program.get(), GL_ACTIVE_UNIFORM_BLOCKS, &active);
    EXPECT_EQ(active, 3);
    GLint loose = 0;  // every uniform in a block: no location to look up
    glGetProgramiv(program.get(), GL_ACTIVE_UNIFORMS, &loose);
    GLint in_blocks = 0;
    for (GLint k = 0; k < loose; ++k) {
        const GLuint index = GLuint(k);
        GLint block = -1;
        glGetActiveUniformsiv(program.get(), 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
        in_blocks += block >= 0;
    }
    EXPECT_EQ(in_blocks, loose);
}

}  // namespace
