// The composition's writing tools (host/compose): what shader_compose.cpp and each mirror kind's
// row (compose/kinds/*.cpp) write a shader's text with. Internal to the composition layer.
#pragma once
#include "compose/shader_compose.hpp"

#include <set>
#include <sstream>
#include <string>

namespace srefl::compose {

// Appends a file of glsl/ to `out` with its includes resolved, each file once (`seen`), each
// under a `#line 1 K // file` directive (K: glsl_file_number).
void append_resolved(const std::string& file, std::set<std::string>& seen, std::string& out);

// The declaration of a highp sampler of `type` on unit / binding u (a macro's body: u is its parameter).
std::string sampler_declaration(Target target, const std::string& type);

// A shader being written: the host's defines (before every file), then the files, each once.
struct ShaderText {
    std::ostringstream defines;
    std::set<std::string> seen;
    std::string body;
    void file(const std::string& glsl_file) { append_resolved(glsl_file, seen, body); }
};

// The shader's text: the target's prologue (with the bindings the text names), the defines, the files.
std::string finished(Target target, const ShaderText& text);

// What the floor's and the probe's shaders decided before their kinds write their terms.
struct TermsContext {
    const FloorVariant& v;
    ShaderText& text;
    Target target;
    bool paper;       // the paper's method (v.method)
    bool filtered;    // the flat mirrors' edges filtered over the pixel's footprint (this stage)
    const char* rho;  // the light's radius as the terms read it: srefl_light_size[light].x, or 0.0
};

struct MirrorKind;

// A mirror kind's occlusion hook SREFL_HOST_<name>_UNBLOCKED<parameters>: the term `e` kept, or
// dropped where the path through S (`point`, found only where the term is lit) is blocked; scaled
// by Fresnel's factor where the kind has Fresnel. fresnel_call: the factor's function and its
// arguments before the object's index (the kind's own where empty).
std::string unblocked_hook(const FloorVariant& v, const MirrorKind& kind, const std::string& name, const std::string& point,
                           const char* parameters = "(F, L, light, k, e)", const std::string& fresnel_call = "");

}  // namespace srefl::compose
