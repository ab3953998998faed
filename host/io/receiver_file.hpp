// The points file of `srefl probe` (docs/usage.md, "probe"): one receiver a line, `x y z nx ny nz`,
// whitespace-separated; `#` starts a comment; blank lines are skipped; the normal is normalized.
#pragma once
#include "receiver.hpp"

#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl {

// Limits (docs/usage.md): the file's size and its receivers, so that a mistaken path (a huge
// file) fails at once, and the GPU's receiver texture stays within GL's guaranteed sizes.
constexpr std::size_t kMaxReceiverFileBytes = 64u << 20;  // 64 MiB
constexpr std::size_t kMaxReceivers = 1'000'000;
// A line (without its newline): six numbers and a comment fit many times over; a file without
// newlines (/dev/zero) is refused after this many bytes, not read until memory runs out.
constexpr std::size_t kMaxReceiverLineBytes = 4096;

// A malformed line, a zero or non-finite normal, a non-finite coordinate, past the limits, or an
// unreadable file: the message is "PATH: line K: what is wrong" (or "PATH: what is wrong").
struct ReceiverFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// name: the file's name for the messages.
std::vector<Receiver> parse_receivers(std::istream& in, const std::string& name);
std::vector<Receiver> read_receivers(const std::string& path);

}  // namespace srefl
