// The floor rectangle and pixel grid of a floor map (contract: `srefl floor`).
// Column i covers x in [x0 + i dx, x0 + (i+1) dx]; row j (top row j = 0) covers
// z in [z0 + j dz, z0 + (j+1) dz].
#pragma once
#include <glm/vec2.hpp>
#include <vector>

namespace srefl {

struct FloorGrid {
    double x0 = -4.0, z0 = -4.0, x1 = 4.0, z1 = 4.0;
    int width = 256, height = 256;

    double dx() const { return (x1 - x0) / width; }
    double dz() const { return (z1 - z0) / height; }
    // Floor point (x, z) at fractional pixel coordinates (u, v) in [0, width] x [0, height].
    glm::dvec2 at(double u, double v) const { return {x0 + u * dx(), z0 + v * dz()}; }
};

// A grey float image, row 0 at the top (the row covering z0), row-major.
struct Image {
    int width = 0, height = 0;
    std::vector<float> pixels;

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h, 0.0f) {}
    float& at(int i, int j) { return pixels[static_cast<size_t>(j) * width + i]; }
    float at(int i, int j) const { return pixels[static_cast<size_t>(j) * width + i]; }
};

}  // namespace srefl
