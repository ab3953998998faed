// Messages stay one printable line (issue 16): what a message quotes from the input (a key, a
// type, a file name, an argument) may hold newlines, NUL, terminal escape sequences or bytes
// that are not UTF-8. printable() writes those as \n, \r, \t, \0 and \xNN, keeps valid UTF-8
// (but escapes C1 controls, U+0080..U+009F) and leaves the rest as it is; it is idempotent.
#pragma once
#include <string>
#include <string_view>

namespace srefl {

std::string printable(std::string_view text);

// A name quoted from the input (a key, a type, a token) cut to its first max bytes and "..."
// (never inside a UTF-8 sequence), so that a 1 MB key gives a short message, not a 1 MB line.
constexpr size_t kMaxQuotedName = 64;
std::string shortened(std::string_view text, size_t max = kMaxQuotedName);
// A JSON parser's message, whose "last read: '...'" may quote a whole 1 MB string, shortened.
std::string shortened_json_error(const std::string& what);

}  // namespace srefl
