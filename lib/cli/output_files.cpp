// Atomic output: every output is written to a temporary file in the target's
// directory and renamed into place only when the whole run succeeded, so a
// failed run leaves no partial file and an existing output is never damaged.
// rename() within one directory is atomic on POSIX file systems. The
// temporaries are also removed when a signal ends the run, and swept up by
// the next run when a SIGKILL left them (temporary_files.h). A device, FIFO
// or socket (-o /dev/null) is written to directly instead.
#include <meshtex/cli.h>

#include "temporary_files.h"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace meshtex::cli {

// Writes in pieces of at most 4 MiB, so `progress` (null: none) moves on a
// slow disk or pipe.
static void write_all(int fd, const std::string& bytes, const std::string& path, Progress* progress = nullptr) {
    constexpr size_t kPiece = size_t(4) << 20;
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, std::min(kPiece, bytes.size() - done));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(ExitStatus::OutputFailed, path, fmt::format("cannot write: {}", std::strerror(errno)));
        done += size_t(n);
        if (progress) progress->set(done);
    }
}

// Writes `bytes` to a new temporary file in `path`'s directory and returns
// its name; on failure nothing is left behind.
static std::string write_temp_beside(const std::string& path, const std::string& bytes, Progress* progress = nullptr) {
    std::string temp;
    int fd = create_temporary(path, temp);
    if (fd < 0) throw Error(ExitStatus::OutputFailed, path, fmt::format("cannot create: {}", std::strerror(errno)));
    // The temporary is created 0600; give the file the mode a plain open() would.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    try {
        write_all(fd, bytes, path, progress);
    } catch (...) {
        ::close(fd);
        remove_temporary(temp);
        throw;
    }
    if (::close(fd) != 0) {
        remove_temporary(temp);
        throw Error(ExitStatus::OutputFailed, path, fmt::format("cannot write: {}", std::strerror(errno)));
    }
    return temp;
}

// Whether `path` exists as something other than a file or directory: a
// device (/dev/null), a FIFO or a socket. Such a target is written to
// directly at commit: renaming a temporary over it would replace the device
// node with a regular file (as root, /dev/null itself).
static bool is_special_file(const std::string& path) {
    struct stat target{};
    return ::stat(path.c_str(), &target) == 0 && !S_ISREG(target.st_mode) && !S_ISDIR(target.st_mode);
}

static void write_directly(const std::string& path, const std::string& bytes) {
    int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) throw Error(ExitStatus::OutputFailed, path, fmt::format("cannot open: {}", std::strerror(errno)));
    try {
        write_all(fd, bytes, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
}

static void rename_into_place(const std::string& temp, const std::string& path) {
    if (commit_temporary(temp, path) != 0) {
        int error = errno;
        remove_temporary(temp);
        throw Error(ExitStatus::OutputFailed, path, fmt::format("cannot rename into place: {}", std::strerror(error)));
    }
}

void Program::write_file(const std::string& path, std::string bytes) {
    if (path == "-") {
        if (report_path_ == "-")
            throw Error(ExitStatus::Usage, "", "--report - and the output both go to standard output");
        for (const auto& staged : outputs_)
            if (staged.path == "-")
                throw Error(ExitStatus::Usage, "", "more than one output goes to standard output");
        outputs_.push_back({path, "", std::move(bytes)});
        return;
    }
    struct stat target{};
    if (::stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode))
        throw Error(ExitStatus::OutputFailed, path, "is a directory");
    if (is_special_file(path)) {
        outputs_.push_back({path, "", std::move(bytes)});
        return;
    }
    if (int swept = sweep_stale_temporaries(path))
        note(path, fmt::format("removed {} temporary file{} that a killed run left", swept, swept == 1 ? "" : "s"));
    std::string temp;
    {
        Progress progress(*this, "write", bytes.size(), path);
        temp = write_temp_beside(path, bytes, &progress);
    }
    outputs_.push_back({path, std::move(temp), std::move(bytes)});
}

const std::string* Program::staged_file(const std::string& path) const {
    for (auto it = outputs_.rbegin(); it != outputs_.rend(); ++it)
        if (it->path == path) return &it->bytes;
    return nullptr;
}

void Program::commit_outputs() {
    for (auto& staged : outputs_) {
        if (staged.committed) continue;
        if (staged.path == "-") {
            Progress progress(*this, "write", staged.bytes.size(), "<stdout>");
            write_all(STDOUT_FILENO, staged.bytes, "standard output", &progress);
        } else if (staged.temp.empty()) {
            write_directly(staged.path, staged.bytes);
        } else {
            rename_into_place(staged.temp, staged.path);
        }
        staged.committed = true;
        staged.temp.clear();
        staged.bytes.clear();
        staged.bytes.shrink_to_fit();
    }
}

void Program::discard_outputs() {
    for (auto& staged : outputs_)
        if (!staged.temp.empty()) remove_temporary(staged.temp);
    outputs_.clear();
}

// GNU Make syntax for a target or prerequisite: a space and '#' escaped with
// a backslash, '$' doubled.
static std::string make_escape(const std::string& path) {
    std::string out;
    for (char c : path) {
        if (c == ' ' || c == '#') out += '\\';
        if (c == '$') out += '$';
        out += c;
    }
    return out;
}

// The depfile in the form GCC's -MD -MP writes: the rule, then an empty
// rule for every prerequisite, so Make treats one that was deleted or
// renamed as out of date instead of stopping with "No rule to make target".
std::string depfile_text(const std::vector<std::string>& targets, const std::vector<std::string>& prerequisites) {
    std::string rule;
    for (const auto& target : targets) {
        if (!rule.empty()) rule += ' ';
        rule += make_escape(target);
    }
    rule += ':';
    std::vector<std::string> named;
    for (const auto& input : prerequisites) {
        if (input == "-" || std::find(named.begin(), named.end(), input) != named.end()) continue;
        named.push_back(input);
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on " " + std::string.
        rule += ' ';
        rule += make_escape(input);
    }
    rule += '\n';
    for (const auto& input : named) {
        rule += '\n';
        rule += make_escape(input);
        rule += ":\n";
    }
    return rule;
}

// The targets the depfile names: --depfile-target, else every output file.
std::vector<std::string> Program::depfile_targets() const {
    if (!depfile_target_.empty()) return {depfile_target_};
    std::vector<std::string> targets;
    for (const auto& staged : outputs_)
        if (staged.path != "-") targets.push_back(staged.path);
    return targets;
}

void Program::write_depfile() {
    std::vector<std::string> targets = depfile_targets();
    if (targets.empty()) throw Error(ExitStatus::Usage, depfile_path_, kDepfileNeedsTarget);
    std::string text = depfile_text(targets, inputs_);
    if (is_special_file(depfile_path_)) return write_directly(depfile_path_, text);
    sweep_stale_temporaries(depfile_path_);
    rename_into_place(write_temp_beside(depfile_path_, text), depfile_path_);
}

}  // namespace meshtex::cli
