#include "gl/program_cache.hpp"

#include "gl/gl_program.hpp"
#include "gl/scene_uniforms.hpp"
#include "gl/sphere_tables.hpp"
#include "shader_interface.hpp"

namespace srefl {

GLuint ProgramCache::get(const FloorVariant& variant, FloorStage vertex, FloorStage fragment) {
    const auto key = std::make_tuple(variant, vertex, fragment);
    auto it = programs_.find(key);
    if (it != programs_.end()) return it->second.get();
    GlProgram program = link_program(compose_floor_shader(variant, vertex, Target::gl330),
                                     compose_floor_shader(variant, fragment, Target::gl330));
    SceneUniforms::bind_blocks(program.get());
    bind_uniform_block(program.get(), kBlockGrid, kBindingGrid);
    bind_uniform_block(program.get(), kBlockView, kBindingView);
    bind_uniform_block(program.get(), kBlockTrace, kBindingTrace);
    bind_uniform_block(program.get(), kBlockFootprint, kBindingFootprint);
    if (variant.sphere_table > 0) SphereTables::bind_sampler(program.get());
    return programs_.emplace(key, std::move(program)).first->second.get();
}

}  // namespace srefl
