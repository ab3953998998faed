// `srefl stability [--out FILE] [--catalog DIR] [--cpu] [--only NAME]`: runs the stability catalog
// (issue 5, tests/stability/) and writes its Markdown table (docs/stability.md) to FILE or stdout.
// Exit 0 when every case passes (no NaN/Inf, GPU exact within its bound), 1 when one does not.
#include "cli.hpp"
#include "gl/egl_context.hpp"
#include "io/atomic_file.hpp"
#include "stability/report.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

namespace srefl::cli {

int stability_command(Args args) {
    const auto out = args.value("--out");
    const auto dir_arg = args.value("--catalog");
    const auto only = args.value("--only");
    const bool cpu = args.flag("--cpu");
    args.expect_empty();
    if (out) output_arg("--out", *out);
    const std::string dir = stability::find_catalog(dir_arg.value_or(""));
    if (dir.empty())
        throw UsageError(dir_arg ? "--catalog: no catalog.json in \"" + *dir_arg + "\""
                                 : "no tests/stability/catalog.json here or beside the executable: give --catalog DIR");
    std::vector<stability::Case> cases;
    try {
        cases = stability::load_catalog(dir);
    } catch (const SceneError& e) {
        throw SceneFileError(e.what());
    }
    std::unique_ptr<EglContext> context;
    if (!cpu) context = EglContext::create();
    std::vector<stability::CaseResult> results;
    for (const stability::Case& c : cases) {
        if (only && c.name != *only) continue;
        results.push_back(stability::run_case(c, !cpu));
        const auto& r = results.back();
        std::fprintf(stderr, "%-28s %s  gpu rel-L1 %.2e (bound %.0e)\n", c.name.c_str(), r.pass() ? "ok  " : "FAIL",
                     r.gpu_exact.rel_l1, r.bound);
    }
    if (only && results.empty()) throw UsageError("--only: no case \"" + *only + "\" in the catalog");
    std::string command = "build/srefl stability";
    if (out) command += " --out " + *out;
    if (cpu) command += " --cpu";
    const std::string page = stability::markdown(results, context ? context->description() : "none (--cpu)", command);
    if (out) {
        write_file_atomic(*out, page);
    } else {
        std::cout << page;
    }
    for (const auto& r : results)
        if (!r.pass()) {
            std::fprintf(stderr, "srefl: stability: case %s fails\n", r.name.c_str());
            return 1;
        }
    return 0;
}

}  // namespace srefl::cli
