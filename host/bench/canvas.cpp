#include "bench/canvas.hpp"

#include "io/image_io.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

namespace srefl::bench {
namespace {

// 5x7 glyphs, one string of 7 rows x 5 columns each ('#' on), after the HD44780's font.
const std::map<char, const char*>& font() {
    static const std::map<char, const char*> glyphs = {
        {'0', " ### #   ##  ### # ###  ##   # ### "}, {'1', "  #   ##    #    #    #    #   ### "},
        {'2', " ### #   #    #   #   #   #   #####"}, {'3', "#####   #   #     #     ##   # ### "},
        {'4', "   #   ##  # # #  # #####   #    # "}, {'5', "######    ####     #    ##   # ### "},
        {'6', "  ##  #   #    #### #   ##   # ### "}, {'7', "#####    #   #   #   #    #    #   "},
        {'8', " ### #   ##   # ### #   ##   # ### "}, {'9', " ### #   ##   # ####    #   #  ##  "},
        {'A', " ### #   ##   ##   #######   ##   #"}, {'B', "#### #   ##   ##### #   ##   ##### "},
        {'C', " ### #   ##    #    #    #   # ### "}, {'D', "###  #  # #   ##   ##   ##  # ###  "},
        {'E', "######    #    #### #    #    #####"}, {'F', "######    #    #### #    #    #    "},
        {'G', " ### #   ##    # ####   ##   # ####"}, {'H', "#   ##   ##   #######   ##   ##   #"},
        {'I', " ###   #    #    #    #    #   ### "}, {'J', "  ###   #    #    #    # #  #  ##  "},
        {'K', "#   ##  # # #  ##   # #  #  # #   #"}, {'L', "#    #    #    #    #    #    #####"},
        {'M', "#   ### ### # ## # ##   ##   ##   #"}, {'N', "#   ##   ###  ## # ##  ###   ##   #"},
        {'O', " ### #   ##   ##   ##   ##   # ### "}, {'P', "#### #   ##   ##### #    #    #    "},
        {'Q', " ### #   ##   ##   ## # ##  #  ## #"}, {'R', "#### #   ##   ##### # #  #  # #   #"},
        {'S', " #####    #     ###     #    ##### "}, {'T', "#####  #    #    #    #    #    #  "},
        {'U', "#   ##   ##   ##   ##   ##   # ### "}, {'V', "#   ##   ##   ##   ##   # # #   #  "},
        {'W', "#   ##   ##   ## # ## # ## # # # # "}, {'X', "#   ##   # # #   #   # # #   ##   #"},
        {'Y', "#   ##   ##   # # #   #    #    #  "}, {'Z', "#####    #   #   #   #   #    #####"},
        {'.', "                          ##   ##  "}, {'-', "               #####               "},
        {'+', "       #    #  #####  #    #       "}, {'^', "  #   # # #   #                    "},
        {'=', "          #####     #####          "}, {'(', "   #   #   #    #    #     #     # "},
        {')', " #     #     #    #    #   #   #   "}, {'/', "    #    #   #   #   #   #    #    "},
        {':', "      ##   ##        ##   ##       "}, {'_', "                              #####"},
        {',', "                    ##    #   #    "}, {'*', "     #   # # # #   #   # # #   #   "},
        {'%', "##   ##  #   #   #   #   #  ##   ##"}, {'<', "   #   #   #   #     #     #     # "},
        {'>', " #     #     #     #   #   #   #   "},
    };
    return glyphs;
}

}  // namespace

Canvas::Canvas(int width, int height, Rgb bg) : width_(width), height_(height), rgb_(size_t(width) * height * 3) {
    fill_rect(0, 0, width, height, bg);
}

void Canvas::pixel(int x, int y, Rgb c) {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
    std::uint8_t* p = &rgb_[(size_t(y) * width_ + x) * 3];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
}

void Canvas::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = std::max(0, y0); y < std::min(height_, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(width_, x1); ++x) pixel(x, y, c);
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, int thickness, int dash) {
    const double length = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, int(std::ceil(length * 2.0)));  // half-pixel steps
    const int lo = -(thickness - 1) / 2, hi = thickness / 2;
    for (int k = 0; k <= steps; ++k) {
        if (dash > 0 && int(k * length / steps / dash) % 2 == 1) continue;
        const int x = int(std::lround(x0 + (x1 - x0) * k / steps)), y = int(std::lround(y0 + (y1 - y0) * k / steps));
        for (int a = lo; a <= hi; ++a)
            for (int b = lo; b <= hi; ++b) pixel(x + a, y + b, c);
    }
}

void Canvas::marker(double xc, double yc, Marker m, int r, Rgb c) {
    const int x = int(std::lround(xc)), y = int(std::lround(yc));
    for (int b = -r; b <= r; ++b)
        for (int a = -r; a <= r; ++a) {
            const bool on = m == Marker::square    ? true
                            : m == Marker::circle  ? a * a + b * b <= r * r
                            : m == Marker::diamond ? std::abs(a) + std::abs(b) <= r
                                                   : 2 * std::abs(a) <= b + r;  // triangle, point up
            if (on) pixel(x + a, y + b, c);
        }
}

void Canvas::text(int x, int y, const std::string& s, Rgb c, int scale) {
    for (size_t k = 0; k < s.size(); ++k) {
        auto g = font().find(char(std::toupper(static_cast<unsigned char>(s[k]))));
        if (g == font().end()) continue;  // space and anything unknown: blank
        for (int row = 0; row < 7; ++row)
            for (int col = 0; col < 5; ++col)
                if (g->second[row * 5 + col] == '#')
                    fill_rect(x + (int(k) * 6 + col) * scale, y + row * scale, x + (int(k) * 6 + col + 1) * scale,
                              y + (row + 1) * scale, c);
    }
}

void Canvas::write_png(const std::string& path) const { write_png_rgb(path, width_, height_, rgb_); }

}  // namespace srefl::bench
