#include "io/image_io.hpp"

#include <png.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>

namespace srefl {

void write_pfm(const std::string& path, const Image& image) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError("cannot write " + path);
    out << "Pf\n" << image.width << " " << image.height << "\n-1.0\n";
    static_assert(sizeof(float) == 4, "PFM needs 32-bit floats");
    for (int j = image.height - 1; j >= 0; --j)  // bottom row first; x86 and ARM are little endian
        out.write(reinterpret_cast<const char*>(&image.pixels[static_cast<size_t>(j) * image.width]),
                  static_cast<std::streamsize>(image.width * sizeof(float)));
    if (!out) throw IoError("cannot write " + path);
}

Image read_pfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError("cannot open " + path);
    std::string magic;
    int w = 0, h = 0;
    double scale = 0.0;
    in >> magic >> w >> h >> scale;
    in.get();
    if (magic != "Pf" || w <= 0 || h <= 0 || scale >= 0.0 || w > 65536 || h > 65536)
        throw IoError(path + ": not a little-endian grey PFM");
    Image image(w, h);
    for (int j = h - 1; j >= 0; --j)
        in.read(reinterpret_cast<char*>(&image.pixels[static_cast<size_t>(j) * w]),
                static_cast<std::streamsize>(w * sizeof(float)));
    if (!in) throw IoError(path + ": truncated");
    return image;
}

std::uint8_t srgb8(double v) {
    v = std::clamp(v, 0.0, 1.0);
    const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

namespace {

void write_png(const std::string& path, int width, int height, int color_type, const std::uint8_t* rows,
               size_t stride) {
    std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "wb"), &std::fclose);
    if (!file) throw IoError("cannot write " + path);
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw IoError("libpng: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw IoError("libpng could not write " + path);
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, width, height, 8, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int j = 0; j < height; ++j) png_write_row(png, const_cast<png_bytep>(rows + j * stride));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
}

}  // namespace

void write_png_tonemapped(const std::string& path, const Image& image) {
    std::vector<float> lit;
    for (float v : image.pixels)
        if (v > 0.0f && std::isfinite(v)) lit.push_back(v);
    double white = 1.0;
    if (!lit.empty()) {
        const size_t k = std::min(lit.size() - 1, static_cast<size_t>(0.995 * lit.size()));
        std::nth_element(lit.begin(), lit.begin() + k, lit.end());
        white = lit[k];
    }
    std::vector<std::uint8_t> grey(image.pixels.size());
    for (size_t p = 0; p < grey.size(); ++p) grey[p] = srgb8(image.pixels[p] / white);
    write_png(path, image.width, image.height, PNG_COLOR_TYPE_GRAY, grey.data(), image.width);
}

void write_png_rgb(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
    write_png(path, width, height, PNG_COLOR_TYPE_RGB, rgb.data(), static_cast<size_t>(width) * 3);
}

}  // namespace srefl
