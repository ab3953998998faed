// A real GPU compiler's cost of a fragment shader (issue 25): Mesa's AMD Vulkan driver RADV,
// with no AMD GPU present, makes a "null hardware" device of a named family (RADV_FORCE_FAMILY)
// that cannot draw but compiles pipelines through ACO, its shader compiler; with
// VK_KHR_pipeline_executable_properties it reports the fragment shader's statistics.
// These are the compiler's static estimates for that GPU, not measured times.
//
// The compile runs in a child process (fork): RADV's family and the loader's driver
// (VK_ICD_FILENAMES) are read from the environment, which the child sets before it opens the
// Vulkan loader (dlopen), so the calling process's own Vulkan or OpenGL state is never touched
// and srefl needs no Vulkan library to start. GL-free. The child's stderr (RADV's warning that the
// null device is not conformant) is dropped unless SREFL_ACO_VERBOSE is set.
#pragma once
#include <string>
#include <vector>

namespace srefl::vk {

struct AcoStats {
    std::string why_not;  // "" when compiled; else "RADV not available: ..." or the failure
    std::string device;   // e.g. "RADV NAVI21"
    int instructions = 0, sgprs = 0, vgprs = 0, spilled_sgprs = 0, spilled_vgprs = 0;
    int code_size = 0;           // bytes
    int subgroups_per_simd = 0;  // occupancy: waves a SIMD can hold at these register counts
    int latency = 0;             // ACO's estimate of one wave's cycles, alone on its SIMD
    int inverse_throughput = 0;  // ACO's estimate of cycles per wave with the SIMD full (its cost in a busy frame)
    int subgroup_size = 0;       // the fragment shader's wave: 32 or 64 fragments
    bool ok() const { return why_not.empty(); }
};

// The families the bench reports: RDNA2, RDNA3, GCN5.
const std::vector<std::string>& aco_families();

// "" where RADV can be tried (its driver manifest, radeon_icd.*.json, is installed), else
// "RADV not available: <why>". A "" does not promise the compile works (the loader, the family):
// aco_stats says.
std::string radv_missing();

// A pipeline's two stages, Vulkan GLSL 450 (a full #version 450 text each).
struct AcoShaderText {
    std::string vertex, fragment;
};

// Compiles each pair into one graphics pipeline for each family (a RADV_FORCE_FAMILY name:
// "navi21", "gfx1100", "vega10", ...) and returns the fragment shader's statistics:
// result[shader][family]. Descriptor layout and colour formats follow the shaders' declarations.
// One child process a family compiles every shader. Never throws: every failure is in why_not.
std::vector<std::vector<AcoStats>> aco_stats(const std::vector<AcoShaderText>& shaders,
                                             const std::vector<std::string>& families);

// One pair on one family.
AcoStats aco_stats(const std::string& vertex_glsl, const std::string& fragment_glsl, const std::string& family);

}  // namespace srefl::vk
