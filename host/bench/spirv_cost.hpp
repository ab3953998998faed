// A device-independent cost of a shader (issue 15, item 3): the instructions of its optimized
// SPIR-V, split by the kind of unit a GPU runs them on. llvmpipe's timings are CPU timings; these
// counts are what any GPU's compiler starts from.
//
// Classes (one SPIR-V instruction counts once, whatever its vector width):
//   transcendental  what a GPU runs on its special-function unit (NVIDIA's MUFU, AMD's
//                   transcendental unit at 1/4 rate): GLSL.std.450 Sin ... InverseSqrt (trig,
//                   exp, log, pow, sqrt, inversesqrt), Length, Distance, Normalize and Refract (one
//                   sqrt or inversesqrt each), MatrixInverse and SmoothStep (a reciprocal); and
//                   every division and remainder (OpFDiv, OpFRem, OpFMod, integer ones): no GPU
//                   has a divider, x / y is rcp(y) on the special-function unit, then a multiply.
//   texture         OpImage* that reach the texture unit: sample, fetch, gather, read, write,
//                   query (not OpSampledImage or OpImage, which only combine or split handles).
//   branch          OpBranchConditional, OpSwitch, OpKill, OpTerminateInvocation,
//                   OpDemoteToHelperInvocation: the points where a warp may diverge.
//   alu             arithmetic, conversion, comparison, logic, select, bit and derivative
//                   instructions and the other GLSL.std.450 ones (min, max, fma, floor, clamp ...).
//   other           the rest: loads and stores (uniform reads), access chains, composite
//                   construct/extract and shuffles (register moves), phis, labels, plain
//                   branches, merges, returns.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace srefl::bench {

struct InstructionMix {
    int alu = 0, transcendental = 0, texture = 0, branch = 0, other = 0;
    int counted() const { return alu + transcendental + texture + branch; }  // "other" left out
};
InstructionMix operator-(const InstructionMix& a, const InstructionMix& b);
InstructionMix operator+(const InstructionMix& a, const InstructionMix& b);

struct SpirvCost {
    // Every instruction of every function body: both sides of every branch, what llvmpipe (which
    // runs an if's sides under a mask) and a GPU warp whose fragments diverge both pay.
    InstructionMix all;
    // The entry point's most and least expensive path from its first block to a return (by
    // counted instructions): what a warp whose fragments all take the same way pays, e.g. the
    // sphere's cutoff skipping its solve. A loop left in the code is walked once.
    InstructionMix longest_path, shortest_path;
    int loops_left = 0;   // OpLoopMerge still there after unrolling: their bodies counted once
    int functions = 0;    // function bodies (1 once the optimizer has inlined everything)
};

// The cost of a SPIR-V module given as its words (little-endian host order, magic first).
// Throws std::invalid_argument when the words are not a well-formed module.
SpirvCost count_spirv(const std::vector<std::uint32_t>& words);

// Sets the Unroll hint on every loop (OpLoopMerge's loop control), so that spirv-opt's
// loop-unroll pass, part of -O, fully unrolls those whose trip count is a constant (the passes
// of -O unroll only loops marked so). Returns how many loops it marked.
int mark_loops_unroll(std::vector<std::uint32_t>& words);

}  // namespace srefl::bench
