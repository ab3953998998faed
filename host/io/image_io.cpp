#include "io/image_io.hpp"

#include "io/atomic_file.hpp"

#include <png.h>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace srefl {

void write_pfm(const std::string& path, const Image& image) {
    static_assert(sizeof(float) == 4, "PFM needs 32-bit floats");
    AtomicFile out(path);
    out.write("Pf\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n");
    for (int j = image.height - 1; j >= 0; --j)  // bottom row first; x86 and ARM are little endian
        out.write(&image.pixels[static_cast<size_t>(j) * image.width], static_cast<size_t>(image.width) * sizeof(float));
    out.commit();
}

void write_pfm_rgb(const std::string& path, int width, int height, const std::vector<float>& rgb) {
    AtomicFile out(path);
    out.write("PF\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n");
    for (int j = height - 1; j >= 0; --j)
        out.write(&rgb[static_cast<size_t>(j) * width * 3], static_cast<size_t>(width) * 3 * sizeof(float));
    out.commit();
}

namespace {

struct PfmHeader {
    int width = 0, height = 0, channels = 1;
    size_t length = 0;  // bytes up to the first pixel
};

// "Pf", white space, width, white space, height, white space, a negative scale, one white space
// byte. Digits only (no signs, no exponents in the sizes), at most 128 bytes.
PfmHeader parse_pfm_header(std::string_view b, const std::string& name, int channels = 1) {
    const auto bad = [&](const char* what) {
        return IoError(name + ": not a little-endian " + (channels == 3 ? "colour" : "grey") + " PFM (" + what + ")");
    };
    size_t i = 0;
    const auto space = [&] {
        if (i >= b.size() || !std::isspace(static_cast<unsigned char>(b[i]))) throw bad("header");
        while (i < b.size() && i < 128 && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
    };
    const auto side = [&] {
        long long v = 0;
        size_t digits = 0;
        while (i < b.size() && std::isdigit(static_cast<unsigned char>(b[i])) && digits < 7) v = v * 10 + (b[i++] - '0'), ++digits;
        if (digits == 0 || v < 1 || v > kPfmMaxSide) throw bad("size");
        return static_cast<int>(v);
    };
    if (b.substr(0, 2) != (channels == 3 ? "PF" : "Pf")) throw bad("magic");
    i = 2;
    space();
    PfmHeader h;
    h.channels = channels;
    h.width = side();
    space();
    h.height = side();
    space();
    const size_t start = i;
    while (i < b.size() && i - start < 32 && !std::isspace(static_cast<unsigned char>(b[i]))) ++i;
    const std::string scale_text(b.substr(start, i - start));
    char* end = nullptr;
    const double scale = std::strtod(scale_text.c_str(), &end);
    if (scale_text.empty() || *end != '\0' || !(scale < 0.0) || !std::isfinite(scale)) throw bad("scale");
    if (i >= b.size() || !std::isspace(static_cast<unsigned char>(b[i]))) throw bad("header");
    h.length = i + 1;
    if (static_cast<long long>(h.width) * h.height > kPfmMaxPixels)
        throw IoError(name + ": " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                      " is past the limit of " + std::to_string(kPfmMaxPixels) + " pixels");
    return h;
}

size_t pixel_bytes(const PfmHeader& h) { return static_cast<size_t>(h.width) * h.height * h.channels * sizeof(float); }

Image pixels_from(const PfmHeader& h, const char* data) {
    Image image(h.width, h.height);
    const size_t row = static_cast<size_t>(h.width) * sizeof(float);
    for (int j = h.height - 1, k = 0; j >= 0; --j, ++k)
        std::memcpy(&image.pixels[static_cast<size_t>(j) * h.width], data + k * row, row);
    return image;
}

std::string size_mismatch(const std::string& name, const PfmHeader& h, size_t have) {
    return name + ": the header says " + std::to_string(h.width) + "x" + std::to_string(h.height) + " (" +
           std::to_string(h.length + pixel_bytes(h)) + " bytes), the file has " + std::to_string(have);
}

}  // namespace

Image decode_pfm(std::string_view bytes, const std::string& name) {
    const PfmHeader h = parse_pfm_header(bytes, name);
    if (bytes.size() != h.length + pixel_bytes(h)) throw IoError(size_mismatch(name, h, bytes.size()));
    return pixels_from(h, bytes.data() + h.length);
}

namespace {

// The file's bytes, after the header's size check (read_pfm's reasons: see there).
struct PfmBytes {
    PfmHeader header;
    std::string bytes;
};
PfmBytes read_pfm_bytes(const std::string& path, bool colour_too);

}  // namespace

Image read_pfm(const std::string& path) {
    const PfmBytes f = read_pfm_bytes(path, false);
    return pixels_from(f.header, f.bytes.data() + f.header.length);
}

std::vector<Image> read_pfm_channels(const std::string& path) {
    const PfmBytes f = read_pfm_bytes(path, true);
    const PfmHeader& h = f.header;
    if (h.channels == 1) return {pixels_from(h, f.bytes.data() + h.length)};
    std::vector<Image> planes(3, Image(h.width, h.height));
    const char* data = f.bytes.data() + h.length;
    for (int j = h.height - 1, k = 0; j >= 0; --j, ++k)
        for (int i = 0; i < h.width; ++i)
            for (int c = 0; c < 3; ++c)
                std::memcpy(&planes[size_t(c)].at(i, j), data + ((size_t(k) * h.width + i) * 3 + c) * sizeof(float),
                            sizeof(float));
    return planes;
}

void write_pfm_rgb(const std::string& path, const std::vector<Image>& planes) {
    if (planes.size() != 3) throw std::logic_error("write_pfm_rgb takes 3 planes");
    const int w = planes[0].width, h = planes[0].height;
    AtomicFile out(path);
    out.write("PF\n" + std::to_string(w) + " " + std::to_string(h) + "\n-1.0\n");
    std::vector<float> row(static_cast<size_t>(w) * 3);
    for (int j = h - 1; j >= 0; --j) {  // bottom row first, as the grey map's
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < 3; ++c) row[size_t(i) * 3 + c] = planes[size_t(c)].at(i, j);
        out.write(row.data(), row.size() * sizeof(float));
    }
    out.commit();
}

namespace {

PfmBytes read_pfm_bytes(const std::string& path, bool colour_too) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw IoError(path + ": " + std::strerror(errno));
    std::unique_ptr<int, void (*)(int*)> closer(new int(fd), [](int* f) { ::close(*f), delete f; });
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) throw IoError(path + ": not a regular file");
    // Read up to the header's limit first, so that a header promising more than the file holds is
    // refused before the pixels are allocated.
    const auto read_all = [&](char* p, size_t n) {
        size_t got = 0;
        while (got < n) {
            const ssize_t r = ::read(fd, p + got, n - got);
            if (r < 0 && errno == EINTR) continue;
            if (r < 0) throw IoError(path + ": " + std::strerror(errno));
            if (r == 0) break;
            got += static_cast<size_t>(r);
        }
        return got;
    };
    std::string head(static_cast<size_t>(std::min<off_t>(st.st_size, 256)), '\0');
    head.resize(read_all(head.data(), head.size()));
    const PfmHeader h = parse_pfm_header(head, path, colour_too && head.substr(0, 2) == "PF" ? 3 : 1);
    const size_t file_size = static_cast<size_t>(st.st_size);
    if (file_size != h.length + pixel_bytes(h)) throw IoError(size_mismatch(path, h, file_size));
    std::string bytes(file_size, '\0');
    std::memcpy(bytes.data(), head.data(), head.size());
    if (read_all(bytes.data() + head.size(), file_size - head.size()) != file_size - head.size())
        throw IoError(path + ": truncated while reading");
    return {h, std::move(bytes)};
}

}  // namespace

std::uint8_t srgb8(double v) {
    v = std::clamp(v, 0.0, 1.0);
    const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
    return static_cast<std::uint8_t>(std::lround(s * 255.0));
}

namespace {

// libpng reports through these instead of printing to stderr: the first error ends the write
// (longjmp), warnings are dropped (they are about the data srefl made, not the user's).
struct PngSink {
    AtomicFile* file;
    std::string error;
};

void png_write_bytes(png_structp png, png_bytep data, png_size_t size) {
    auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
    try {
        sink->file->write(data, size);
        return;
    } catch (const IoError& e) {
        sink->error = e.what();
    }
    png_error(png, "write failed");  // outside the handler: it does not return
}
void png_flush_nothing(png_structp) {}
void png_on_error(png_structp png, png_const_charp message) {
    auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
    if (sink->error.empty()) sink->error = sink->file->path() + ": libpng: " + message;
    png_longjmp(png, 1);
}
void png_on_warning(png_structp, png_const_charp) {}

void write_png(const std::string& path, int width, int height, int color_type, const std::uint8_t* rows,
               size_t stride) {
    AtomicFile file(path);
    PngSink sink{&file, {}};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, png_on_error, png_on_warning);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
        png_destroy_write_struct(&png, nullptr);
        throw IoError(path + ": libpng: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw IoError(sink.error.empty() ? path + ": libpng could not write it" : sink.error);
    }
    png_set_write_fn(png, &sink, png_write_bytes, png_flush_nothing);
    png_set_IHDR(png, info, width, height, 8, color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int j = 0; j < height; ++j) png_write_row(png, const_cast<png_bytep>(rows + j * stride));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    file.commit();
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

void write_png_tonemapped_rgb(const std::string& path, const std::vector<Image>& planes) {
    if (planes.size() != 3) throw std::logic_error("write_png_tonemapped_rgb takes 3 planes");
    // One white for the three channels (the brightest channel's 99.5th percentile), so hues stay.
    const size_t n = planes[0].pixels.size();
    std::vector<float> lit;
    for (size_t p = 0; p < n; ++p) {
        const float v = std::max({planes[0].pixels[p], planes[1].pixels[p], planes[2].pixels[p]});
        if (v > 0.0f && std::isfinite(v)) lit.push_back(v);
    }
    double white = 1.0;
    if (!lit.empty()) {
        const size_t k = std::min(lit.size() - 1, static_cast<size_t>(0.995 * lit.size()));
        std::nth_element(lit.begin(), lit.begin() + k, lit.end());
        white = lit[k];
    }
    std::vector<std::uint8_t> rgb(n * 3);
    for (size_t p = 0; p < n; ++p)
        for (int c = 0; c < 3; ++c) rgb[p * 3 + size_t(c)] = srgb8(planes[size_t(c)].pixels[p] / white);
    write_png_rgb(path, planes[0].width, planes[0].height, rgb);
}

void write_png_rgb(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
    write_png(path, width, height, PNG_COLOR_TYPE_RGB, rgb.data(), static_cast<size_t>(width) * 3);
}

}  // namespace srefl
