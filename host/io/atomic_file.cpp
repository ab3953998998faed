#include "io/atomic_file.hpp"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <sys/stat.h>
#include <unistd.h>

namespace srefl {
namespace {

std::string folder_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string name_of(const std::string& path) {
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// A symlink's final target (so the link survives the rename); the path itself otherwise.
std::string resolve_links(const std::string& path) {
    std::string p = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st;
        if (lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
        char buf[PATH_MAX];
        const ssize_t n = readlink(p.c_str(), buf, sizeof buf - 1);
        if (n <= 0) return p;
        const std::string target(buf, static_cast<size_t>(n));
        p = target[0] == '/' ? target : folder_of(p) + "/" + target;
    }
    return p;
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path) : path_(path), final_(resolve_links(path)) {
    struct stat st;
    if (stat(final_.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) fail("is a folder");
    if (stat(final_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        fd_ = ::open(final_.c_str(), O_WRONLY | O_CLOEXEC);  // a device or FIFO: in place
        if (fd_ < 0) fail(std::strerror(errno));
        return;
    }
    std::string temp = folder_of(final_) + "/." + name_of(final_) + ".srefl-XXXXXX";
    fd_ = mkstemp(temp.data());
    if (fd_ < 0) fail(std::string("cannot create a file beside it: ") + std::strerror(errno));
    temp_ = temp;
    // mkstemp makes 0600; an output gets what open(2) would have given it (0666 less the umask).
    const mode_t mask = umask(0);
    umask(mask);
    fchmod(fd_, 0666 & ~mask);
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!temp_.empty()) ::unlink(temp_.c_str());
}

void AtomicFile::fail(const std::string& reason) { throw IoError(path_ + ": " + reason); }

void AtomicFile::write(const void* data, std::size_t size) {
    if (fd_ < 0) fail("already closed");
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd_, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(std::string("cannot write: ") + (n < 0 ? std::strerror(errno) : "no progress"));
        p += n;
        size -= static_cast<size_t>(n);
    }
}

void AtomicFile::commit() {
    if (fd_ < 0) fail("already closed");
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(std::string("cannot write: ") + std::strerror(errno));
    if (temp_.empty()) return;
    if (std::rename(temp_.c_str(), final_.c_str()) != 0) fail(std::string("cannot replace it: ") + std::strerror(errno));
    temp_.clear();
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
    AtomicFile file(path);
    file.write(bytes);
    file.commit();
}

void check_output_path(const std::string& path) {
    if (path.empty()) throw IoError("\"\": an empty file name");
    const std::string target = resolve_links(path);
    struct stat st;
    if (stat(target.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) throw IoError(path + ": is a folder");
        if (!S_ISREG(st.st_mode)) {
            if (access(target.c_str(), W_OK) != 0) throw IoError(path + ": " + std::strerror(errno));
            return;  // written in place
        }
    }
    const std::string folder = folder_of(target);
    if (stat(folder.c_str(), &st) != 0) throw IoError(path + ": no folder " + folder);
    if (!S_ISDIR(st.st_mode)) throw IoError(path + ": " + folder + " is not a folder");
    // access(2) says yes to root in a read-only place; creating the temporary file is the test.
    std::string probe = folder + "/." + name_of(target) + ".srefl-XXXXXX";
    const int fd = mkstemp(probe.data());
    if (fd < 0) throw IoError(path + ": cannot write in " + folder + ": " + std::strerror(errno));
    ::close(fd);
    ::unlink(probe.c_str());
}

void finish_stdout() {
    // std::cout writes through stdout (sync_with_stdio): flushing stdout first keeps its errno.
    if (std::fflush(stdout) != 0) throw IoError(std::string("stdout: cannot write: ") + std::strerror(errno));
    std::cout.flush();
    if (!std::cout || std::ferror(stdout)) throw IoError("stdout: cannot write: a write failed");
}

}  // namespace srefl
