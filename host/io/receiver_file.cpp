#include "io/receiver_file.hpp"

#include "scene.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace srefl {
namespace {

// One number of a line: the whole token, finite (strtod accepts "inf" and "nan": refused).
bool parse_number(const std::string& token, double& value) {
    if (token.empty()) return false;
    char* end = nullptr;
    errno = 0;
    value = std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size() && errno != ERANGE && std::isfinite(value);
}

// Printable excerpt of a bad token for the message (one line, at most 32 characters).
std::string excerpt(const std::string& token) {
    std::string out;
    for (char c : token.substr(0, 32)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
    return token.size() > 32 ? out + "..." : out;
}

// std::getline with a bound: reads up to the next '\n' but stops once the line passes max bytes
// (a file without newlines, /dev/zero, must not be read into memory whole). False at the end.
bool read_line(std::istream& in, std::string& line, std::size_t max, bool& too_long) {
    line.clear();
    too_long = false;
    std::streambuf* buf = in.rdbuf();
    for (;;) {
        const int c = buf->sbumpc();
        if (c == std::char_traits<char>::eof()) {
            in.setstate(std::ios::eofbit);
            return !line.empty();
        }
        if (c == '\n') return true;
        if (line.size() == max) {
            too_long = true;
            return true;
        }
        line += static_cast<char>(c);
    }
}

}  // namespace

std::vector<Receiver> parse_receivers(std::istream& in, const std::string& name) {
    std::vector<Receiver> receivers;
    std::string line;
    std::size_t number = 0, bytes = 0;
    auto fail = [&](const std::string& what) {
        throw ReceiverFileError(name + ": line " + std::to_string(number) + ": " + what);
    };
    bool too_long = false;
    while (read_line(in, line, kMaxReceiverLineBytes, too_long)) {
        ++number;
        if (too_long) fail("longer than " + std::to_string(kMaxReceiverLineBytes) + " bytes");
        bytes += line.size() + 1;
        if (bytes > kMaxReceiverFileBytes)
            throw ReceiverFileError(name + ": larger than " + std::to_string(kMaxReceiverFileBytes >> 20) + " MiB");
        const std::size_t hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        std::vector<std::string> tokens;
        for (std::string t; fields >> t;) tokens.push_back(t);
        if (tokens.empty()) continue;
        if (tokens.size() != 6)
            fail("needs 6 numbers, x y z nx ny nz; has " + std::to_string(tokens.size()));
        double v[6];
        for (int k = 0; k < 6; ++k)
            if (!parse_number(tokens[size_t(k)], v[k])) fail("not a finite number: \"" + excerpt(tokens[size_t(k)]) + "\"");
        // The scene's bound on coordinates (docs/usage.md, "Limits"): squares and fourth powers of
        // the distances to the scene stay inside float32 on the GPU (1e30 would overflow them).
        for (int k = 0; k < 3; ++k)
            if (!(std::abs(v[k]) <= kSceneMaxLength))
                fail("the point's coordinates must be in [-1e+07, 1e+07], " + std::string("xyz").substr(size_t(k), 1) +
                     " is " + excerpt(tokens[size_t(k)]));
        const glm::dvec3 n{v[3], v[4], v[5]};
        // The largest component first, so a tiny or huge normal neither underflows nor overflows.
        const double scale = std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)});
        if (!(scale > 0.0)) fail("the normal (nx ny nz) is zero");
        if (receivers.size() == kMaxReceivers) fail("more than " + std::to_string(kMaxReceivers) + " receivers");
        receivers.push_back({{v[0], v[1], v[2]}, glm::normalize(n / scale)});
    }
    if (in.bad()) throw ReceiverFileError(name + ": cannot be read");
    return receivers;
}

std::vector<Receiver> read_receivers(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ReceiverFileError(path + ": cannot be opened");
    return parse_receivers(in, path);
}

}  // namespace srefl
