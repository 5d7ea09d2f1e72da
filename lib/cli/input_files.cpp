// Reading whole inputs. Every reader gets the complete bytes, from a file or
// a pipe, so no format reader ever seeks (OpenMesh's readers return empty
// meshes from pipes for that reason).
#include <meshtex/cli.h>

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace meshtex::cli {

// `progress` counts the bytes read (its total is the file's size, 0 for a pipe).
static std::string read_descriptor(int fd, const std::string& path, size_t size_hint, Progress& progress) {
    std::string bytes;
    bytes.reserve(size_hint);
    char chunk[1 << 16];
    for (;;) {
        ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw Error(ExitStatus::InvalidInput, path, fmt::format("cannot read: {}", std::strerror(errno)));
        if (n == 0) break;
        bytes.append(chunk, size_t(n));
        progress.set(bytes.size());
    }
    return bytes;
}

std::string Program::read_file(const std::string& path) {
    inputs_.push_back(path);
    if (path == "-") {
        Progress progress(*this, "read", 0, "<stdin>");
        return read_descriptor(STDIN_FILENO, path, 1 << 20, progress);
    }
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error(ExitStatus::InvalidInput, path, fmt::format("cannot open: {}", std::strerror(errno)));
    struct stat info{};
    ::fstat(fd, &info);
    if (S_ISDIR(info.st_mode)) {
        ::close(fd);
        throw Error(ExitStatus::InvalidInput, path, "is a directory");
    }
    try {
        const size_t size = S_ISREG(info.st_mode) ? size_t(info.st_size) : 0;
        Progress progress(*this, "read", size, path);
        std::string bytes = read_descriptor(fd, path, size, progress);
        ::close(fd);
        return bytes;
    } catch (...) {
        ::close(fd);
        throw;
    }
}

}  // namespace meshtex::cli
