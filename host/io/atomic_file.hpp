// Writing an output file so that it is either the old file or the complete new one, never a piece
// (issue 16): the bytes go to a temporary file beside the target, every write and the final close
// are checked, and only then is the temporary renamed over the target (rename is atomic within a
// file system, so a kill -9 at any moment leaves the old file; a leftover ".NAME.srefl-XXXXXX"
// beside it is the only trace). A target that exists and is not a regular file (/dev/null,
// /dev/stdout, a FIFO) cannot be replaced: it is written in place, every write checked.
// A symbolic link is followed: the file it points to is replaced, the link stays.
#pragma once
#include "io/io_error.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace srefl {

class AtomicFile {
public:
    // Opens the temporary file; IoError ("PATH: reason") if it cannot.
    explicit AtomicFile(const std::string& path);
    ~AtomicFile();  // without commit(): the temporary is removed, the target untouched
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const void* data, std::size_t size);  // IoError on a short or failed write
    void write(std::string_view text) { write(text.data(), text.size()); }
    void commit();  // close (checked), then rename over the target; IoError on failure
    const std::string& path() const { return path_; }

private:
    [[noreturn]] void fail(const std::string& reason);
    std::string path_;  // the target as given (for messages)
    std::string final_; // the file the rename replaces (the link's target for a symlink)
    std::string temp_;  // empty when writing in place
    int fd_ = -1;
};

// The whole of `bytes` into `path`, atomically as above.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Before the work (issue 16): IoError "PATH: reason" unless `path` can be written as an output:
// its folder exists, is a folder and is writable, and the path itself is not a folder.
void check_output_path(const std::string& path);

// The standard output after a command printed to it: flushed and checked; IoError "stdout: reason".
void finish_stdout();

}  // namespace srefl
