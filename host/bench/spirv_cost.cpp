#include "bench/spirv_cost.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace srefl::bench {
namespace {

// SPIR-V's opcodes (the unified specification, section 3.49) and GLSL.std.450's instruction
// numbers that the classes of spirv_cost.hpp name.
enum Op : std::uint32_t {
    kExtInstImport = 11, kExtInst = 12, kEntryPoint = 15, kFunction = 54, kFunctionEnd = 56,
    kLoopMerge = 246, kLabel = 248, kBranch = 249, kBranchConditional = 250, kSwitch = 251, kKill = 252,
    kReturn = 253, kReturnValue = 254, kUnreachable = 255, kTerminateInvocation = 4416,
    kDemoteToHelperInvocation = 5380,
};
constexpr std::uint32_t kMagic = 0x07230203;
constexpr std::uint32_t kLoopControlUnroll = 0x1;

enum class Kind { alu, transcendental, texture, branch, other };

bool in(std::uint32_t v, std::uint32_t lo, std::uint32_t hi) { return v >= lo && v <= hi; }

Kind glsl_std_450_kind(std::uint32_t number) {
    // Sin 13 ... InverseSqrt 32 (trig, hyperbolic, Pow, Exp, Log, Exp2, Log2, Sqrt, InverseSqrt);
    // MatrixInverse 34, SmoothStep 49 (a reciprocal); Length 66, Distance 67, Normalize 69,
    // Refract 72 (one sqrt or inversesqrt).
    if (in(number, 13, 32) || number == 34 || number == 49 || number == 66 || number == 67 || number == 69 ||
        number == 72)
        return Kind::transcendental;
    return Kind::alu;
}

Kind opcode_kind(std::uint32_t op) {
    if (in(op, 134, 141)) return Kind::transcendental;  // OpUDiv ... OpFMod: rcp on the SFU
    // OpImageSample* ... OpImageWrite, OpImageQuery*, OpImageSparse* (but OpImageSparseTexelsResident 316).
    if (in(op, 87, 99) || in(op, 101, 107) || in(op, 305, 315) || op == 320) return Kind::texture;
    if (op == kBranchConditional || op == kSwitch || op == kKill || op == kTerminateInvocation ||
        op == kDemoteToHelperInvocation)
        return Kind::branch;
    // Conversions 109-124, arithmetic 126-152 (OpSNegate ... OpSMulExtended), relational and
    // logical 154-191 (OpAny ... OpFUnordGreaterThanEqual, OpSelect 169), bit 194-205, derivatives 207-215.
    if (in(op, 109, 124) || in(op, 126, 152) || in(op, 154, 191) || in(op, 194, 205) || in(op, 207, 215))
        return Kind::alu;
    return Kind::other;
}

void add(InstructionMix& m, Kind k) {
    switch (k) {
        case Kind::alu: ++m.alu; break;
        case Kind::transcendental: ++m.transcendental; break;
        case Kind::texture: ++m.texture; break;
        case Kind::branch: ++m.branch; break;
        case Kind::other: ++m.other; break;
    }
}

std::string literal_string(const std::vector<std::uint32_t>& w, std::size_t first, std::size_t end) {
    std::string s;
    for (std::size_t i = first; i < end; ++i)
        for (int b = 0; b < 4; ++b) {
            const char c = char((w[i] >> (8 * b)) & 0xff);
            if (c == '\0') return s;
            s += c;
        }
    return s;
}

// Calls f(index of the first word, opcode, word count) for every instruction after the header.
template <class F>
void for_each_instruction(const std::vector<std::uint32_t>& w, F f) {
    if (w.size() < 5 || w[0] != kMagic) throw std::invalid_argument("SPIR-V: no module header (magic 0x07230203)");
    for (std::size_t i = 5; i < w.size();) {
        const std::uint32_t count = w[i] >> 16, op = w[i] & 0xffff;
        if (count == 0 || i + count > w.size())
            throw std::invalid_argument("SPIR-V: instruction at word " + std::to_string(i) + " runs past the end");
        f(i, op, count);
        i += count;
    }
}

struct Block {
    InstructionMix mix;
    std::vector<std::uint32_t> successors;  // label ids
    std::uint32_t loop_merge = 0;           // a loop header's merge block
};

InstructionMix path_extreme(const std::vector<std::uint32_t>& order, const std::map<std::uint32_t, Block>& blocks,
                            bool longest) {
    if (order.empty()) return {};
    std::map<std::uint32_t, std::size_t> position;
    for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = k;
    // Blocks are in dominance order (SPIR-V requires it), so an edge to an earlier block is a
    // loop's back edge; it leaves the loop instead (to the header's merge block): one trip.
    std::vector<InstructionMix> best(order.size());
    for (std::size_t k = order.size(); k-- > 0;) {
        const Block& b = blocks.at(order[k]);
        bool found = false;
        InstructionMix pick;
        for (std::uint32_t s : b.successors) {
            // A loop left in the code runs once (spirv_cost.hpp): its header enters the body,
            // not straight to its merge block (zero trips).
            if (b.loop_merge != 0 && s == b.loop_merge && b.successors.size() > 1) continue;
            auto p = position.find(s);
            if (p == position.end()) continue;
            std::size_t next = p->second;
            if (next <= k) {  // back edge to header order[next]
                const std::uint32_t merge = blocks.at(order[next]).loop_merge;
                auto m = position.find(merge);
                if (merge == 0 || m == position.end() || m->second <= k) continue;
                next = m->second;
            }
            const InstructionMix& c = best[next];
            if (!found || (longest ? c.counted() > pick.counted() : c.counted() < pick.counted())) pick = c;
            found = true;
        }
        best[k] = b.mix + pick;
    }
    return best[0];
}

}  // namespace

InstructionMix operator-(const InstructionMix& a, const InstructionMix& b) {
    return {a.alu - b.alu, a.transcendental - b.transcendental, a.texture - b.texture, a.branch - b.branch,
            a.other - b.other};
}

InstructionMix operator+(const InstructionMix& a, const InstructionMix& b) {
    return {a.alu + b.alu, a.transcendental + b.transcendental, a.texture + b.texture, a.branch + b.branch,
            a.other + b.other};
}

SpirvCost count_spirv(const std::vector<std::uint32_t>& w) {
    SpirvCost cost;
    std::uint32_t glsl_std_450 = 0, entry = 0, function = 0, label = 0;
    bool in_function = false;
    std::map<std::uint32_t, std::map<std::uint32_t, Block>> blocks;  // function -> label -> block
    std::map<std::uint32_t, std::vector<std::uint32_t>> order;       // function -> labels in order
    for_each_instruction(w, [&](std::size_t i, std::uint32_t op, std::uint32_t count) {
        if (op == kExtInstImport && count >= 3 && literal_string(w, i + 2, i + count) == "GLSL.std.450")
            glsl_std_450 = w[i + 1];
        if (op == kEntryPoint && count >= 3 && entry == 0) entry = w[i + 2];
        if (op == kFunction) {
            if (count < 5) throw std::invalid_argument("SPIR-V: short OpFunction");
            in_function = true, function = w[i + 2], label = 0;
            ++cost.functions;
            return;
        }
        if (op == kFunctionEnd) {
            in_function = false;
            return;
        }
        if (!in_function) return;
        if (op == kLabel) {
            label = w[i + 1];
            order[function].push_back(label);
        }
        Kind kind = opcode_kind(op);
        if (op == kExtInst && count >= 5)
            kind = w[i + 3] == glsl_std_450 && glsl_std_450 != 0 ? glsl_std_450_kind(w[i + 4]) : Kind::other;
        add(cost.all, kind);
        if (label == 0) return;  // OpFunctionParameter
        Block& b = blocks[function][label];
        add(b.mix, kind);
        if (op == kLoopMerge) {
            ++cost.loops_left;
            b.loop_merge = w[i + 1];
        }
        if (op == kBranch) b.successors.push_back(w[i + 1]);
        if (op == kBranchConditional) b.successors.insert(b.successors.end(), {w[i + 2], w[i + 3]});
        if (op == kSwitch) {  // selector, default, then (literal, label) pairs: 32-bit selectors here
            b.successors.push_back(w[i + 2]);
            for (std::size_t k = i + 4; k < i + count; k += 2) b.successors.push_back(w[k]);
        }
    });
    if (entry != 0 && blocks.count(entry)) {
        cost.longest_path = path_extreme(order[entry], blocks[entry], true);
        cost.shortest_path = path_extreme(order[entry], blocks[entry], false);
    }
    return cost;
}

int mark_loops_unroll(std::vector<std::uint32_t>& w) {
    int marked = 0;
    std::vector<std::size_t> merges;
    for_each_instruction(w, [&](std::size_t i, std::uint32_t op, std::uint32_t count) {
        if (op == kLoopMerge && count >= 4) merges.push_back(i);
    });
    for (std::size_t i : merges) {
        // Only a control without parameters is rewritten (the words stay as they are); glslang
        // writes None unless the source asks for [[dont_unroll]] or a dependency length.
        if ((w[i] >> 16) == 4 && w[i + 3] == 0) {
            w[i + 3] = kLoopControlUnroll;
            ++marked;
        }
    }
    return marked;
}

}  // namespace srefl::bench
