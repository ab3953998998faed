#include "io/printable.hpp"

#include <cstdio>

namespace srefl {
namespace {

// The length of the valid UTF-8 sequence starting at s[i] (2..4), or 0 if there is none.
size_t utf8_length(std::string_view s, size_t i) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
    if (n == 0 || c >= 0xF5 || i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k)
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
    // Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8.
    if (c == 0xE0 && byte(i + 1) < 0xA0) return 0;
    if (c == 0xED && byte(i + 1) > 0x9F) return 0;
    if (c == 0xF0 && byte(i + 1) < 0x90) return 0;
    if (c == 0xF4 && byte(i + 1) > 0x8F) return 0;
    if (c == 0xC2 && byte(i + 1) < 0xA0) return 0;  // C1 controls (U+0080..U+009F): escaped
    return n;
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
            ++i;
        } else if (const size_t n = c >= 0x80 ? utf8_length(text, i) : 0) {
            out.append(text.substr(i, n));
            i += n;
        } else {
            if (c == '\n') out += "\\n";
            else if (c == '\r') out += "\\r";
            else if (c == '\t') out += "\\t";
            else if (c == 0) out += "\\0";
            else {
                char buf[5];
                std::snprintf(buf, sizeof buf, "\\x%02X", c);
                out += buf;
            }
            ++i;
        }
    }
    return out;
}

std::string shortened(std::string_view text, size_t max) {
    if (text.size() <= max) return std::string(text);
    size_t n = max;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // a continuation byte
    return std::string(text.substr(0, n)) + "...";
}

std::string shortened_json_error(const std::string& what) {
    // nlohmann: "...; last read: 'TOKEN'" and perhaps "; expected ...".
    const std::string mark = "last read: '";
    const size_t at = what.find(mark);
    if (at == std::string::npos) return shortened(what, 512);
    const size_t from = at + mark.size();
    size_t to = what.rfind("'; expected");
    if (to == std::string::npos || to < from) to = what.size() > from && what.back() == '\'' ? what.size() - 1 : what.size();
    return what.substr(0, from) + shortened(what.substr(from, to - from)) + shortened(what.substr(to), 512);
}

}  // namespace srefl
