// The files `srefl bench` writes: results.csv (one row per scene x method x N x variant) and
// report.md (the tables, the machine, the renderer, the date, the command).
#pragma once
#include "bench/bench_runner.hpp"

#include <string>

namespace srefl::bench {

struct ReportContext {
    std::string renderer;  // EglContext::description()
    std::string cpu;       // model name and core count
    std::string date;      // UTC, ISO 8601
    std::string command;   // the command line that made it
    std::string load;      // the 1-minute load average at the start and the end (shared machines)
};

void write_csv(const std::string& path, const BenchResult& result);
// shader_cost.csv: the device-independent cost table (cost_suite.hpp), one row per case; not
// written (and false returned) when the table is empty (the tools were missing).
bool write_cost_csv(const std::string& path, const BenchResult& result);
void write_report(const std::string& path, const BenchResult& result, const BenchOptions& options,
                  const ReportContext& context);

// The machine's CPU from /proc/cpuinfo ("unknown" elsewhere) and the current UTC date.
std::string cpu_description();
std::string utc_now();
std::string load_average();  // the first field of /proc/loadavg, "?" elsewhere

}  // namespace srefl::bench
