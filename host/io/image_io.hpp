// Image files: grey float PFM (the floor map's exact values) and PNG (for viewing).
#pragma once
#include "floor_grid.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl {

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Grey float32 PFM: "Pf", scale -1.0 (little endian), rows bottom-first as the format defines,
// so image row height-1 (the bottom of the displayed picture) is written first.
void write_pfm(const std::string& path, const Image& image);
Image read_pfm(const std::string& path);

// 8-bit grey PNG of a floor map, tone-mapped: E / E_white, E_white the 99.5th percentile of the
// lit pixels (so a few hot pixels don't darken the rest), clamped, sRGB-encoded.
void write_png_tonemapped(const std::string& path, const Image& image);

// 8-bit RGB PNG, rows top-first, 3 bytes a pixel.
void write_png_rgb(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

// sRGB transfer function of a linear value in [0, 1], as an 8-bit code.
std::uint8_t srgb8(double linear);

}  // namespace srefl
