// A small RGB rasterizer for the bench's plot (no Python, no plotting library): lines, markers,
// rectangles and a 5x7 bitmap font (upper case, digits, a few signs; lower case is drawn upper).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace srefl::bench {

struct Rgb {
    std::uint8_t r, g, b;
};

enum class Marker { circle, square, diamond, triangle };

class Canvas {
public:
    Canvas(int width, int height, Rgb background);
    int width() const { return width_; }
    int height() const { return height_; }
    void pixel(int x, int y, Rgb c);
    void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
    // A line `thickness` pixels wide; dash > 0 draws dash pixels on, dash off.
    void line(double x0, double y0, double x1, double y1, Rgb c, int thickness = 1, int dash = 0);
    void marker(double x, double y, Marker m, int radius, Rgb c);
    // Text with its top-left corner at (x, y), each font pixel drawn scale x scale.
    void text(int x, int y, const std::string& s, Rgb c, int scale = 2);
    static int text_width(const std::string& s, int scale = 2) { return int(s.size()) * 6 * scale; }
    void write_png(const std::string& path) const;

private:
    int width_, height_;
    std::vector<std::uint8_t> rgb_;
};

}  // namespace srefl::bench
