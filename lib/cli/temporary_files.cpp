// Temporary files of atomic output and their removal on signals
// (temporary_files.h).
//
// The signal handler may only call async-signal-safe functions, so the
// registry is a fixed table of path buffers, each published by an atomic
// state: the handler reads a path only once its writer has finished it.
// A name is registered before its file is created and unregistered after
// it is renamed, so a signal at any point finds every file that exists, and
// unlinking a name whose file does not exist (yet, or any more) is harmless:
// the process id and random suffix in the name belong to this run alone.
#include "temporary_files.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <ctime>
#include <mutex>
#include <string_view>

namespace meshtex::cli {

namespace {

enum SlotState : int { kFree, kClaimed, kLive };

struct Slot {
    std::atomic<int> state{kFree};
    char path[4096];
};

// A program stages a handful of outputs (mesh, image, preview, report,
// depfile); a temporary that finds no slot is still removed on failure, only
// not on a signal.
constexpr int kSlots = 64;
Slot slots[kSlots];

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

// When this process started, for the sweep's age test: taken at load time.
const timespec process_start = [] {
    timespec now{};
    ::clock_gettime(CLOCK_REALTIME, &now);
    return now;
}();

extern "C" void remove_temporaries_and_reraise(int signal_number) {
    for (Slot& slot : slots)
        if (slot.state.load(std::memory_order_acquire) == kLive) ::unlink(slot.path);
    // SA_RESETHAND restored the default action on entry; the raised signal
    // is delivered when the handler returns and ends the process with it.
    ::raise(signal_number);
}

// Installs the handler for each cleanup signal still at its default action;
// a signal the parent set to be ignored (nohup) stays ignored.
void install_handlers() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int signal_number : kCleanupSignals) {
            struct sigaction current{};
            if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) continue;
            struct sigaction action{};
            action.sa_handler = remove_temporaries_and_reraise;
            sigemptyset(&action.sa_mask);
            action.sa_flags = SA_RESETHAND;
            ::sigaction(signal_number, &action, nullptr);
        }
    });
}

Slot* register_name(const std::string& name) {
    if (name.size() >= sizeof(Slot::path)) return nullptr;
    for (Slot& slot : slots) {
        int expected = kFree;
        if (!slot.state.compare_exchange_strong(expected, kClaimed, std::memory_order_acquire)) continue;
        std::memcpy(slot.path, name.c_str(), name.size() + 1);
        slot.state.store(kLive, std::memory_order_release);
        return &slot;
    }
    return nullptr;
}

void unregister_name(const std::string& name) {
    for (Slot& slot : slots)
        if (slot.state.load(std::memory_order_acquire) == kLive && name == slot.path) {
            slot.state.store(kFree, std::memory_order_release);
            return;
        }
}

std::string directory_of(const std::string& path) {
    size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_of(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// ".TARGET.tmp-", built by appending: GCC 12 warns falsely (-Wrestrict) on
// "." + std::string.
std::string temporary_name_start(const std::string& target) {
    std::string start(".");
    start += base_of(target);
    start += ".tmp-";
    return start;
}

constexpr std::string_view kSuffixChars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
constexpr size_t kSuffixLength = 6;

// Six characters that differ between the attempts of one process and
// between processes; collisions only cost a retry (O_EXCL).
std::string random_suffix() {
    static std::atomic<uint64_t> counter{0};
    timespec now{};
    ::clock_gettime(CLOCK_MONOTONIC, &now);
    uint64_t x = uint64_t(now.tv_nsec) ^ (uint64_t(now.tv_sec) << 30) ^ (uint64_t(::getpid()) << 40) ^
                 (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
    std::string suffix;
    for (size_t i = 0; i < kSuffixLength; ++i) {
        x ^= x >> 33;
        x *= 0xFF51AFD7ED558CCDull;
        x ^= x >> 29;
        suffix += kSuffixChars[x % kSuffixChars.size()];
    }
    return suffix;
}

bool is_suffix(std::string_view text) {
    return text.size() == kSuffixLength && text.find_first_not_of(kSuffixChars) == std::string_view::npos;
}

// The writer's process id in "PID-XXXXXX"; 0 for the legacy "XXXXXX"; -1
// for any other name, which is never touched.
long temporary_writer(std::string_view rest) {
    if (is_suffix(rest)) return 0;
    size_t dash = rest.find('-');
    if (dash == std::string_view::npos || dash == 0 || dash > 9 || !is_suffix(rest.substr(dash + 1))) return -1;
    long pid = 0;
    for (char c : rest.substr(0, dash)) {
        if (c < '0' || c > '9') return -1;
        pid = pid * 10 + (c - '0');
    }
    return pid > 0 ? pid : -1;
}

bool process_exists(long pid) { return ::kill(pid_t(pid), 0) == 0 || errno == EPERM; }

bool older_than_this_process(const struct stat& file) {
    const timespec& m = file.st_mtim;
    return m.tv_sec < process_start.tv_sec ||
           (m.tv_sec == process_start.tv_sec && m.tv_nsec < process_start.tv_nsec);
}

}  // namespace

int create_temporary(const std::string& target, std::string& temp) {
    install_handlers();
    const std::string prefix =
        directory_of(target) + "/" + temporary_name_start(target) + std::to_string(::getpid()) + "-";
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = prefix + random_suffix();
        Slot* slot = register_name(name);
        int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
        if (fd >= 0) {
            temp = std::move(name);
            return fd;
        }
        int error = errno;
        if (slot) slot->state.store(kFree, std::memory_order_release);
        if (error != EEXIST) {
            errno = error;
            return -1;
        }
    }
    errno = EEXIST;
    return -1;
}

int commit_temporary(const std::string& temp, const std::string& target) {
    int result = ::rename(temp.c_str(), target.c_str());
    int error = errno;
    unregister_name(temp);
    errno = error;
    return result;
}

void remove_temporary(const std::string& temp) {
    ::unlink(temp.c_str());
    unregister_name(temp);
}

int sweep_stale_temporaries(const std::string& target) {
    const std::string directory = directory_of(target);
    const std::string own = temporary_name_start(target);
    DIR* dir = ::opendir(directory.c_str());
    if (!dir) return 0;
    int removed = 0;
    while (const dirent* entry = ::readdir(dir)) {
        std::string_view name = entry->d_name;
        if (!name.starts_with(own)) continue;
        long writer = temporary_writer(name.substr(own.size()));
        if (writer < 0 || (writer > 0 && process_exists(writer))) continue;
        const std::string path = directory + "/" + std::string(name);
        struct stat file{};
        if (::lstat(path.c_str(), &file) != 0 || !S_ISREG(file.st_mode) || !older_than_this_process(file)) continue;
        if (::unlink(path.c_str()) == 0) ++removed;
    }
    ::closedir(dir);
    return removed;
}

}  // namespace meshtex::cli
