// The brute force on the GPU (`--method splat`, docs/physics.md "Brute force", "project all points"):
// N photons per light x object pair, from the light into the cone that subtends the object,
// reflected by the law of reflection, counted in the floor pixel they land in, and the counts
// turned into irradiance [W/m^2]. Two compute passes per pair (glsl/splat/): photons (atomic
// integer counts) and resolve (count * weight added to a float map). A light with a size emits
// from its sphere's surface (glsl/splat/photons.comp.glsl with splat/sized_light_origin.glsl: a direction uniform in the
// cone that covers the object's sphere grown by the light's radius, an origin cosine-distributed
// about it; every photon carries I Omega / N, as a point light's), in a program of its own that a
// scene of point lights does not link. Needs a current OpenGL 4.3+
// context (EglContext makes 4.5). The estimate of each pixel's mean is unbiased (box binning
// into the pixel is the pixel mean's definition); its noise falls as N^-1/2.
#pragma once
#include "gl/gl_object.hpp"
#include "floor_grid.hpp"
#include "scene.hpp"

#include <GL/gl.h>
#include <cstdint>
#include <string>
#include <vector>

namespace srefl {

// The composed photon pass (splat/photons.comp.glsl) for a pair whose light is a point or has a
// size (its origin on the light's surface, splat/sized_light_origin.glsl).
std::string splat_photon_source(bool sized_light);
// The photon passes' texts that SplatPass links for a scene: one for its pairs of point lights,
// one for its pairs of lights with a size, each only where the scene has such a pair.
std::vector<std::string> splat_photon_sources(const Scene& scene);

class SplatPass {
public:
    // photons_per_pair in [1, 2^32 - 1]: a pixel's count is a uint (no overflow even if every
    // photon of a pair lands in one pixel). Pairs that cannot reach the floor are skipped.
    SplatPass(const Scene& scene, const FloorGrid& grid, long long photons_per_pair, std::uint32_t seed = 1);
    SplatPass(const SplatPass&) = delete;
    SplatPass& operator=(const SplatPass&) = delete;

    void draw();   // one frame: clear, then photons and resolve for every pair
    Image read();  // the map (row 0 covers z0, as Image)
    Image render() { draw(); return read(); }
    int pairs() const { return int(pairs_.size()); }

private:
    struct Pair {
        bool sized_light;      // photons from the light's sphere (sized_program_)
        GlBuffer ubo;          // SreflSplatPair
        GlBuffer resolve_ubo;  // SreflSplatResolve: w = R I Omega / (N dx dz), the pixels
    };
    FloorGrid grid_;
    long long photons_;
    std::vector<Pair> pairs_;
    GlProgram photons_program_, sized_program_, resolve_program_;  // photons_program_: point lights
    GlBuffer counts_, map_;
};

}  // namespace srefl
