// A file could not be read or written. what() is one line: "PATH: reason".
#pragma once
#include <stdexcept>

namespace srefl {

struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace srefl
