// The `srefl` command line: shared argument handling and the commands (contract: "Commands").
#pragma once
#include "floor_grid.hpp"
#include "method.hpp"
#include "scene_file.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl::cli {

// Bad usage: exit code 2, "srefl: <what>".
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The arguments after the command's name, consumed option by option (options are named with
// their dashes: "-o", "--size"); take the options first, then the positionals.
class Args {
public:
    explicit Args(std::vector<std::string> args) : args_(std::move(args)) {}
    // The next positional argument (not starting with "-"), or UsageError naming `what`.
    std::string positional(const char* what);
    bool flag(const char* name);  // removes the option if present
    std::optional<std::string> value(const char* name);
    std::optional<std::vector<double>> numbers(const char* name, int count);
    std::optional<std::vector<int>> integers(const char* name, int count, int min, int max);
    std::optional<long long> integer(const char* name, long long min, long long max);
    void expect_empty();  // any argument left over is a UsageError

private:
    std::vector<std::string> args_;
};

// Loads a scene; SceneError is reported as "srefl: FILE: what" by main.
struct SceneFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
Scene load_scene_arg(const std::string& path);
Method method_arg(Args& args);  // --method paper|exact|splat, default exact
// The paper's models have no rough mirrors: under Method::paper a scene with some says so on
// stderr, once a run (docs/physics.md "Rough mirrors").
void note_paper_ignores_roughness(const Scene& scene, Method method);
// An output file named by `option`, checked before the work (io/atomic_file.hpp's
// check_output_path): UsageError "OPTION: PATH: reason" if it cannot be written.
std::string output_arg(const char* option, const std::string& path);
FloorGrid grid_args(Args& args);  // --extent X0 Z0 X1 Z1, --size W H (floor_command.cpp)
// The floor shader's limits of a scene that loaded (draw/gpu_limits.hpp), before any GPU work:
// SceneFileError "FILE: objects: ..." past one. With an OpenGL context current, the pair blocks
// against its GL_MAX_UNIFORM_BLOCK_SIZE too (floor_command.cpp).
void check_gpu_limits(const std::string& path, const Scene& scene, Method method, bool context_current = true);
// A scene with a cone whose objects may block each other's light over the map's rectangle
// (draw/occlusion_pairs.hpp; a probe or the camera view, extent null: occlusion on and two
// objects or more): the GPU passes do not occlude with cones yet, so floor, probe and render
// compute it with the double reference (as --cpu), saying so once on stderr. Where none may block
// another the GPU draws cones exactly.
// occludes: false for a method that never occludes (the camera view's paper method), which leaves
// the occlusion out of the question.
bool cones_take_reference(const Scene& scene, const char* command, const FloorGrid* extent, bool occludes = true);
// The same for a cone with Fresnel, whose factor the GPU passes do not take yet (any method).
// cones_beyond_gpu: why the reference must compute the scene (the occlusion or the Fresnel
// factor), or nullptr, saying nothing.
const char* cones_beyond_gpu(const Scene& scene, const FloorGrid* extent, bool occludes = true);
// The window has no reference to fall back on: a scene where cones_take_reference would hold
// (whatever the method: key 2 switches to the exact one) is a SceneFileError naming the first
// cone (exit 2).
void refuse_cones_beyond_gpu_in_view(const std::string& path, const Scene& scene);

int floor_command(Args args);
int points_command(Args args);
int render_command(Args args);
int shader_command(Args args);
int bench_command(Args args);
int view_command(Args args);
int stability_command(Args args);  // issue 5: the stability catalog's table
int compare_command(Args args);
int probe_command(Args args);  // E at receivers on any surface (probe_command.cpp)

}  // namespace srefl::cli
