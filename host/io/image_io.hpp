// Image files: grey float PFM (the floor map's exact values) and PNG (for viewing). Every writer
// replaces its file atomically and checks every write (io/atomic_file.hpp); failures are IoError
// "PATH: reason", one line.
#pragma once
#include "floor_grid.hpp"
#include "io/io_error.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace srefl {

// The largest PFM read_pfm accepts, per side and in pixels (16384^2: the floor command's largest
// map, 1 GiB of floats).
constexpr int kPfmMaxSide = 65536;
constexpr long long kPfmMaxPixels = 16384LL * 16384LL;

// Grey float32 PFM: "Pf", scale -1.0 (little endian), rows bottom-first as the format defines,
// so image row height-1 (the bottom of the displayed picture) is written first.
void write_pfm(const std::string& path, const Image& image);
// Colour float32 PFM: "PF", scale -1.0, rows bottom-first; `rgb` holds width x height pixels of
// 3 floats, rows top-first (image row height-1 is written first).
void write_pfm_rgb(const std::string& path, int width, int height, const std::vector<float>& rgb);
// Reads a PFM; its header is checked against the file's real size before anything is allocated.
Image read_pfm(const std::string& path);
// A grey ("Pf") or colour ("PF", RGB float32 interleaved) PFM as its planes: 1 or 3 images.
std::vector<Image> read_pfm_channels(const std::string& path);
// Colour float32 PFM: "PF", scale -1.0, rows bottom-first, r g b a pixel; planes r, g, b of one size.
void write_pfm_rgb(const std::string& path, const std::vector<Image>& planes);
// The same from the file's bytes (what read_pfm and the fuzz target use); `name` for messages.
Image decode_pfm(std::string_view bytes, const std::string& name);

// 8-bit grey PNG of a floor map, tone-mapped: E / E_white, E_white the 99.5th percentile of the
// lit pixels (so a few hot pixels don't darken the rest), clamped, sRGB-encoded.
void write_png_tonemapped(const std::string& path, const Image& image);

// 8-bit RGB PNG of a colour map's planes r, g, b, tone-mapped as write_png_tonemapped with one
// white for all three (the largest channel's percentile), so a pixel keeps its hue.
void write_png_tonemapped_rgb(const std::string& path, const std::vector<Image>& planes);

// 8-bit RGB PNG, rows top-first, 3 bytes a pixel.
void write_png_rgb(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb);

// sRGB transfer function of a linear value in [0, 1], as an 8-bit code.
std::uint8_t srgb8(double linear);

}  // namespace srefl
