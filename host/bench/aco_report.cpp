#include "bench/aco_report.hpp"

#include "io/atomic_file.hpp"

#include <cstdio>
#include <sstream>

namespace srefl::bench {
namespace {

std::string fraction_cell(double f) {
    if (f == 0.0) return "";
    char s[32];
    std::snprintf(s, sizeof s, "%.2f", f);
    return s;
}

}  // namespace

void write_aco_section(std::ostream& out, const AcoTable& table) {
    out << "\n## GPU cost from a real GPU compiler: ACO's statistics\n\n";
    if (table.rows.empty()) {
        out << "Not measured: " << table.why_not << ".\n";
        return;
    }
    const auto& families = vk::aco_families();
    out << "Each shader (Vulkan GLSL 450, `glslangValidator -V`, no spirv-opt) compiled in one graphics pipeline "
           "(the full-screen triangle's or the view's vertex shader, uniform buffers and samplers at the shader's "
           "bindings, float colour targets) by Mesa's RADV on its null device (`RADV_FORCE_FAMILY`, no GPU: "
           "nothing is drawn) through ACO, and read back with VK_KHR_pipeline_executable_properties. Instructions, "
           "VGPRs and waves (subgroups per SIMD: occupancy) are the compiled fragment shader's; latency and inverse "
           "throughput are ACO's static estimates in cycles of one wave alone on its SIMD and per wave with the "
           "SIMD full, from the code alone, with ACO's fixed guesses: memory latencies, a loop that stays a loop "
           "weighed as 4 trips a nesting level, a branch's side at half weight (Mesa 22.3, seen on probe "
           "shaders), so a row whose code keeps a loop (the sized lights' integrals, the view's floor) reads "
           "well above one trip and a branch's cheap side is half counted. They are a compiler's estimates, "
           "not measured GPU times. The baseline is a PBR floor "
           "(host/bench/pbr_floor.frag.glsl: Lambert + GGX for one light, albedo, normal and ORM textures, a 3x3 "
           "PCF shadow lookup): the floor an app draws anyway. x PBR: the shader's inverse throughput over the "
           "baseline's; term x PBR: the same less the empty floor's (the cost table's terms, once).\n\n";
    out << "| shader |";
    for (const std::string& f : families) out << " " << f << " inv. thr. |";
    out << " " << families[0] << " instr. | VGPRs | waves | latency | x PBR | term x PBR |";
    for (std::size_t f = 1; f < families.size(); ++f) out << " " << families[f] << " x PBR |";
    out << " what |\n|---|";
    for (std::size_t k = 0; k < 2 * families.size() + 6; ++k) out << "---|";
    out << "\n";
    for (const AcoRow& r : table.rows) {
        out << "| " << r.name << " |";
        for (const vk::AcoStats& s : r.stats) out << " " << (s.ok() ? std::to_string(s.inverse_throughput) : "failed") << " |";
        const vk::AcoStats& s = r.stats[0];
        if (s.ok())
            out << " " << s.instructions << " | " << s.vgprs << " | " << s.subgroups_per_simd << " | " << s.latency << " |";
        else
            out << " | | | |";
        out << " " << fraction_cell(table.fraction(r, 0)) << " | " << fraction_cell(table.term_fraction(r, 0)) << " |";
        for (std::size_t f = 1; f < families.size(); ++f) out << " " << fraction_cell(table.fraction(r, f)) << " |";
        out << " " << r.what << " |\n";
    }
    out << table.path_weighted;
}

bool write_aco_csv(const std::string& path, const AcoTable& table) {
    if (table.rows.empty()) return false;
    std::ostringstream out;  // written whole, atomically
    out << "shader,family,device,instructions,vgprs,sgprs,spilled_vgprs,spilled_sgprs,code_size,subgroups_per_simd,"
           "latency,inverse_throughput,subgroup_size,fraction_of_pbr,term_fraction_of_pbr,error\n";
    const auto& families = vk::aco_families();
    for (const AcoRow& r : table.rows)
        for (std::size_t f = 0; f < families.size(); ++f) {
            const vk::AcoStats& s = r.stats[f];
            out << r.name << ',' << families[f] << ",\"" << s.device << "\"," << s.instructions << ',' << s.vgprs << ','
                << s.sgprs << ',' << s.spilled_vgprs << ',' << s.spilled_sgprs << ',' << s.code_size << ','
                << s.subgroups_per_simd << ',' << s.latency << ',' << s.inverse_throughput << ',' << s.subgroup_size << ','
                << fraction_cell(table.fraction(r, f)) << ',' << fraction_cell(table.term_fraction(r, f)) << ",\""
                << s.why_not << "\"\n";
        }
    write_file_atomic(path, out.str());
    return true;
}

}  // namespace srefl::bench
