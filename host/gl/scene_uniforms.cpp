#include "gl/scene_uniforms.hpp"

#include "draw/pack_blocks.hpp"
#include "gl/gl_program.hpp"

#include <algorithm>
#include <string>

namespace srefl {

SceneUniforms::SceneUniforms(const DrawList& drawn, glm::dvec3 origin, double sphere_cutoff) {
    std::vector<PackedBlock> blocks;
    try {
        blocks = pack_floor_blocks(drawn, origin, sphere_cutoff);
    } catch (const BlockLimitError& e) {
        throw GlError(e.what());
    }
    GLint max_block = 16384;
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &max_block);
    for (const PackedBlock& b : blocks)
        if ((b.binding == kBindingCirclePairs || b.binding == kBindingSpherePairs) && b.bytes.size() > size_t(max_block))
            throw GlError("the floor shader takes at most " + std::to_string(max_block / 32) +
                          " light x disc pairs on this OpenGL (GL_MAX_UNIFORM_BLOCK_SIZE)");
    for (const PackedBlock& b : blocks) {
        buffers_.push_back({b.binding, GlBuffer::create()});
        glBindBuffer(GL_UNIFORM_BUFFER, buffers_.back().ubo.get());
        glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(b.bytes.size()), b.bytes.data(), GL_STATIC_DRAW);
    }
    check_gl("scene uniform blocks");
}

void SceneUniforms::bind_blocks(GLuint program) {
    for (const BlockBinding& b : block_bindings())
        if (b.binding != kBindingGrid && b.binding != kBindingView && b.binding != kBindingTrace &&
            b.binding != kBindingFootprint)  // the passes' own
            bind_uniform_block(program, b.name, b.binding);
}

void SceneUniforms::bind() const {
    for (const Buffer& b : buffers_) glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(b.binding), b.ubo.get());
}

}  // namespace srefl
