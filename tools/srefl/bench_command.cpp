// `srefl bench [--out DIR] [--quick] [--size W H] [--aco-only]`: the error-versus-run-time report (issue 4):
// DIR/results.csv, DIR/report.md, DIR/error_vs_time.png, and DIR/shader_cost.csv (issue 15: the
// shaders' instruction counts, where glslangValidator and spirv-opt are installed), DIR/aco_cost.csv
// (issue 25: ACO's statistics, where RADV is installed). Progress on stderr. --aco-only: no GL at
// all, ACO's table and the targets alone (DIR/report.md, DIR/aco_cost.csv; --quick: the targets' rows).
#include "bench/aco_report.hpp"
#include "bench/aco_targets.hpp"
#include "bench/bench_runner.hpp"
#include "bench/error_time_plot.hpp"
#include "bench/report_files.hpp"
#include "cli.hpp"
#include "gl/egl_context.hpp"
#include "io/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace srefl::cli {

int bench_command(Args args) {
    bench::BenchOptions options;
    const std::string out = args.value("--out").value_or("bench");
    options.quick = args.flag("--quick");
    const bool aco_only = args.flag("--aco-only");
    if (auto s = args.integers("--size", 2, 16, 8192)) options.width = (*s)[0], options.height = (*s)[1];
    args.expect_empty();

    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out)) throw UsageError("--out: cannot create the folder " + out);
    for (const char* name : {"/results.csv", "/report.md", "/error_vs_time.png", "/shader_cost.csv", "/aco_cost.csv"})
        output_arg("--out", out + name);

    if (aco_only) {
        // GL-free: the ACO table and its targets alone (report.md, aco_cost.csv).
        for (const char* name : {"/report.md", "/aco_cost.csv"}) output_arg("--out", out + name);
        const bench::AcoTable table = bench::bench_aco_table(bench::aco_shaders(options.quick, {}), options.quick);
        std::ostringstream report;
        report << "# srefl bench --aco-only\n\n- Date: " << bench::utc_now() << "\n- Command: build/srefl bench --aco-only"
               << (options.quick ? " --quick" : "") << " --out " << out << "\n";
        bench::write_targets_section(report, table);
        bench::write_aco_section(report, table);
        write_file_atomic(out + "/report.md", report.str());
        const bool aco = bench::write_aco_csv(out + "/aco_cost.csv", table);
        std::fprintf(stderr, "[bench] wrote %s/report.md%s\n", out.c_str(), aco ? ", aco_cost.csv" : "");
        return 0;
    }
    auto context = EglContext::create();
    std::fprintf(stderr, "[bench] %s\n", context->description().c_str());
    const std::string load_at_start = bench::load_average();
    const bench::BenchResult result = bench::run_bench(options);

    bench::ReportContext report{context->description(), bench::cpu_description(), bench::utc_now(),
                                "build/srefl bench --out " + out + (options.quick ? " --quick" : "") + " --size " +
                                    std::to_string(options.width) + " " + std::to_string(options.height),
                                load_at_start + ", " + bench::load_average()};
    bench::write_csv(out + "/results.csv", result);
    bench::write_report(out + "/report.md", result, options, report);
    bench::write_error_time_plot(out + "/error_vs_time.png", result.rows);
    const bool costs = bench::write_cost_csv(out + "/shader_cost.csv", result);
    const bool aco = bench::write_aco_csv(out + "/aco_cost.csv", result.aco);
    std::fprintf(stderr, "[bench] wrote %s/results.csv, report.md, error_vs_time.png%s%s (%.1f s)\n", out.c_str(),
                 costs ? ", shader_cost.csv" : "", aco ? ", aco_cost.csv" : "", result.seconds);
    return 0;
}

}  // namespace srefl::cli
