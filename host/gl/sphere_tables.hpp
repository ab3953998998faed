// The tabulated exact spheres on GL (docs/physics.md, "The sphere in one fetch"): one R32F layer
// of n x n texels per light x sphere pair, filled on the GPU by the exact solver
// (glsl/floor/sphere_table_fill.frag.glsl) from the scene's blocks, read by
// glsl/floor/sphere_tables.glsl through texture unit kUnitSphereTables. Fill again whenever a
// light or a sphere moves (new blocks), not per frame. Needs a current OpenGL context.
#pragma once
#include "gl/gl_object.hpp"
#include "gl/scene_uniforms.hpp"
#include "compose/shader_compose.hpp"

#include <GL/gl.h>

namespace srefl {

class SphereTables {
public:
    // The tables of the variant (variant.sphere_table > 0, variant.spheres > 0): compiles the fill
    // program and allocates lights x spheres layers. Throws GlError where GL cannot.
    explicit SphereTables(const FloorVariant& variant);
    SphereTables(const SphereTables&) = delete;
    SphereTables& operator=(const SphereTables&) = delete;

    // Every layer from the scene's blocks (the ones the floor pass then reads); leaves the
    // framebuffer, viewport and program unbound.
    void fill(const SceneUniforms& uniforms);
    // The texture array on kUnitSphereTables; and the floor program's sampler pointed at it (GL 3.3
    // has no layout(binding) for samplers).
    void bind() const;
    static void bind_sampler(GLuint floor_program);
    int fills() const { return fills_; }  // how many times fill() ran (the view fills on change only)

private:
    int size_, pairs_, fills_ = 0;
    GlProgram program_;
    GLint pair_location_ = -1;
    GlTexture texture_;
    GlFramebuffer fbo_;
    GlVertexArray vao_;
};

}  // namespace srefl
