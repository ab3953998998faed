// The composed floor shader's programs, each linked once, for every pass that draws it (the map
// pass's, the camera view's floor, footprints and rays). Needs a current OpenGL context.
#pragma once
#include "gl/gl_object.hpp"
#include "compose/shader_compose.hpp"

#include <GL/gl.h>
#include <map>
#include <tuple>

namespace srefl {

class ProgramCache {
public:
    // The program of compose_floor_shader(variant, vertex) and (variant, fragment), GL 3.3: linked
    // the first time, its blocks pointed at their bindings (the scene's and those of the passes'
    // own it declares: grid, view, trace, footprint) and, where the variant reads sphere tables,
    // its sampler at their unit. Throws GlError where it does not compile or link.
    GLuint get(const FloorVariant& variant, FloorStage vertex, FloorStage fragment);

private:
    std::map<std::tuple<FloorVariant, FloorStage, FloorStage>, GlProgram> programs_;
};

}  // namespace srefl
