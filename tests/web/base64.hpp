// Base64 (RFC 4648) of raw bytes: how float32 values and packed uniform blocks travel losslessly
// between the tests and a browser page (JavaScript's atob/btoa on the page's side).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl::test {

inline std::string to_base64(const void* data, size_t size) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto* b = static_cast<const unsigned char*>(data);
    std::string out;
    for (size_t i = 0; i < size; i += 3) {
        const unsigned v = (b[i] << 16) | ((i + 1 < size ? b[i + 1] : 0) << 8) | (i + 2 < size ? b[i + 2] : 0);
        out += digits[(v >> 18) & 63];
        out += digits[(v >> 12) & 63];
        out += i + 1 < size ? digits[(v >> 6) & 63] : '=';
        out += i + 2 < size ? digits[v & 63] : '=';
    }
    return out;
}

inline std::vector<unsigned char> from_base64(const std::string& text) {
    auto value = [](char c) -> int {
        if (c >= 'A' && c <= 'Z') return c - 'A';
        if (c >= 'a' && c <= 'z') return c - 'a' + 26;
        if (c >= '0' && c <= '9') return c - '0' + 52;
        if (c == '+') return 62;
        if (c == '/') return 63;
        return -1;
    };
    std::vector<unsigned char> out;
    unsigned v = 0;
    int bits = 0;
    for (char c : text) {
        if (c == '=') break;
        const int d = value(c);
        if (d < 0) throw std::invalid_argument("not base64");
        v = (v << 6) | unsigned(d);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<unsigned char>((v >> bits) & 0xff));
        }
    }
    return out;
}

}  // namespace srefl::test
