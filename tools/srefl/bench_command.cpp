// `srefl bench [--out DIR] [--quick] [--size W H]`: the error-versus-run-time report (issue 4):
// DIR/results.csv, DIR/report.md, DIR/error_vs_time.png, and DIR/shader_cost.csv (issue 15: the
// shaders' instruction counts, where glslangValidator and spirv-opt are installed), DIR/aco_cost.csv
// (issue 25: ACO's statistics, where RADV is installed). Progress on stderr.
#include "bench/aco_report.hpp"
#include "bench/bench_runner.hpp"
#include "bench/error_time_plot.hpp"
#include "bench/report_files.hpp"
#include "cli.hpp"
#include "gl/egl_context.hpp"

#include <cstdio>
#include <filesystem>

namespace srefl::cli {

int bench_command(Args args) {
    bench::BenchOptions options;
    const std::string out = args.value("--out").value_or("bench");
    options.quick = args.flag("--quick");
    if (auto s = args.integers("--size", 2, 16, 8192)) options.width = (*s)[0], options.height = (*s)[1];
    args.expect_empty();

    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec || !std::filesystem::is_directory(out)) throw UsageError("--out: cannot create the folder " + out);
    for (const char* name : {"/results.csv", "/report.md", "/error_vs_time.png", "/shader_cost.csv", "/aco_cost.csv"})
        output_arg("--out", out + name);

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
