// Bounded Draco decoding: libdraco runs in a forked child process under a
// time and memory budget, and hands its vertex arrays back through a pipe.
//
// Why a process: libdraco trusts counts read from the file (the texture
// coordinate predictor's, for one, runs its rANS bit decoder up to 2^31
// times over an exhausted buffer), and a library call cannot be stopped
// from outside. Validating every such count before decoding would mean
// reimplementing the decoder; a child can simply be killed. Why fork and not
// a helper program: the child needs the bytes, which it inherits, and no
// executable has to be found at run time.
//
// After fork only the calling thread exists in the child, while the
// parent's other threads (TBB workers, the progress bar) may hold locks at
// that instant: the child therefore uses nothing but libdraco, the heap
// (glibc resets its locks in the child) and raw system calls, never the
// parent's thread pool or standard error, and ends with _exit, so no
// atexit handler, static destructor or LeakSanitizer pass runs twice.
#include "draco_decode.h"

#include <draco/compression/decode.h>
#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <new>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define MESHTEX_DRACO_NO_MEMORY_LIMIT 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define MESHTEX_DRACO_NO_MEMORY_LIMIT 1
#endif
#endif

namespace meshtex::io {

using Clock = std::chrono::steady_clock;

// Measured with libdraco 1.5.5 on the 700 x 700 grid of meshtex-bench-grid
// (0.98 M triangles with UVs and normals): 0.8 MiB of edgebreaker data at
// compression levels 7 and 10 take 0.8 to 1.0 s of CPU time to read
// (decode, hand back, weld) and the whole program 190 MiB; sequential and
// lossless encodings (9 and 15 MiB) take less per byte. So legitimate data
// needs about 1.2 s of CPU and 230 bytes of memory per MiB and byte of data.
// The budget allows 10 s a MiB (eight times that, and about three times
// under AddressSanitizer) and 1024 bytes a byte, plus 0.5 s and 1 GiB for
// any data, so that a damaged file of a few KiB is refused within a second
// of CPU time.
DracoBudget draco_budget_for(size_t bytes) {
    const double mib = double(bytes) / (1024.0 * 1024.0);
    return {0.5 + 10.0 * mib, (uint64_t(1) << 30) + 1024 * uint64_t(bytes)};
}

bool draco_memory_limit_applies() {
#ifdef MESHTEX_DRACO_NO_MEMORY_LIMIT
    return false;
#else
    return true;
#endif
}

static DecodedDraco decode_here(std::string_view bytes, const DracoSelector& select, const MeshReadOptions& options,
                                const std::string& where) {
    draco::DecoderBuffer buffer;
    buffer.Init(bytes.data(), bytes.size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) fail(options, "Draco: " + decoded.status().error_msg_string(), where);
    const draco::Mesh& mesh = *decoded.value();
    DecodedDraco result;
    const DracoAttributes attributes = select(mesh, result.dropped);
    result.arrays = vertex_arrays_from_draco(mesh, attributes, options, where);
    return result;
}

// ---------------------------------------------------------------------------
// The child's side: decode, write the result, _exit.

// The first byte of what the child writes.
enum Reply : char { kArrays = 'M', kError = 'E', kOutOfMemory = 'A' };

// Writes all of `size` bytes to `fd`; false when the parent has gone.
static bool write_all(int fd, const void* data, size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
        const ssize_t n = ::write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= size_t(n);
    }
    return true;
}

template <class T>
static bool write_sequence(int fd, const T& items) {
    const uint64_t count = items.size();
    return write_all(fd, &count, sizeof count) && write_all(fd, items.data(), count * sizeof(items[0]));
}

static bool write_arrays(int fd, const DecodedDraco& decoded) {
    const VertexArrays& v = decoded.arrays;
    const char tag = kArrays;
    const uint64_t extra_sets = v.extra_uvs.size(), dropped = decoded.dropped.size();
    bool ok = write_all(fd, &tag, 1) && write_sequence(fd, v.positions) && write_sequence(fd, v.uvs) &&
              write_sequence(fd, v.normals) && write_sequence(fd, v.tangents) &&
              write_all(fd, &extra_sets, sizeof extra_sets);
    for (const std::vector<double>& set : v.extra_uvs) ok = ok && write_sequence(fd, set);
    ok = ok && write_sequence(fd, v.triangles) && write_all(fd, &dropped, sizeof dropped);
    for (const std::string& line : decoded.dropped) ok = ok && write_sequence(fd, line);
    return ok;
}

static bool write_error(int fd, const Error& error) {
    const char tag = kError;
    const int32_t status = int32_t(error.status());
    return write_all(fd, &tag, 1) && write_all(fd, &status, sizeof status) &&
           write_sequence(fd, std::string_view(error.what())) && write_sequence(fd, error.where());
}

// The parent's handlers for its cleanup signals remove the parent's
// temporary files: the child must not run them, so they go back to the
// default action (ignored signals stay ignored).
static void restore_default_signal_actions() {
    for (int signal_number : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
        struct sigaction current{};
        if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler == SIG_IGN) continue;
        struct sigaction action{};
        action.sa_handler = SIG_DFL;
        sigemptyset(&action.sa_mask);
        ::sigaction(signal_number, &action, nullptr);
    }
}

// The child inherits the parent's address space (its mesh, thread stacks,
// libraries), so the limit is what it has now plus the budget. Read from
// /proc with raw calls; without /proc the time budget alone applies.
static void limit_address_space(uint64_t extra) {
    if (extra == 0 || !draco_memory_limit_applies()) return;
    const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
    if (fd < 0) return;
    char text[64] = {};
    const ssize_t n = ::read(fd, text, sizeof text - 1);
    ::close(fd);
    if (n <= 0) return;
    uint64_t pages = 0;
    for (const char* p = text; *p >= '0' && *p <= '9'; ++p) pages = pages * 10 + uint64_t(*p - '0');
    const rlim_t limit = rlim_t(pages * uint64_t(::sysconf(_SC_PAGESIZE)) + extra);
    const rlimit bound{limit, limit};
    ::setrlimit(RLIMIT_AS, &bound);
}

[[noreturn]] static void run_child(int fd, std::string_view bytes, const DracoSelector& select,
                                   const MeshReadOptions& options, const std::string& where, uint64_t memory) {
    restore_default_signal_actions();
    limit_address_space(memory);
    bool written = false;
    try {
        written = write_arrays(fd, decode_here(bytes, select, options, where));
    } catch (const Error& error) {
        written = write_error(fd, error);
    } catch (const std::bad_alloc&) {
        const char tag = kOutOfMemory;
        written = write_all(fd, &tag, 1);
    } catch (...) {
        ::_exit(70);
    }
    ::_exit(written ? 0 : 1);
}

// ---------------------------------------------------------------------------
// The parent's side: read the reply within the budget, or kill the child.

// The child process and the read end of its pipe; whatever way the parent
// leaves, the child is killed if still running, and always reaped.
class DecoderProcess {
public:
    DecoderProcess(pid_t pid, int fd, double cpu_seconds)
        : pid_(pid), fd_(fd), cpu_budget_(cpu_seconds),
          wall_deadline_(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(wall_limit_seconds()))) {
        if (::clock_getcpuclockid(pid, &cpu_clock_) != 0) cpu_clock_ = -1;
    }
    DecoderProcess(const DecoderProcess&) = delete;
    DecoderProcess& operator=(const DecoderProcess&) = delete;
    ~DecoderProcess() {
        ::close(fd_);
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }

    bool over_budget() const { return over_budget_; }
    // Whether the budget ran out on the wall clock (the child got too little CPU).
    bool over_wall_limit() const { return over_wall_limit_; }
    double wall_limit_seconds() const { return kWallFactor * cpu_budget_ + kWallReserve; }

    // Reads exactly `size` bytes; false at the end of the child's output or
    // once it is over its budget (over_budget()).
    bool read(void* data, size_t size) {
        char* p = static_cast<char*>(data);
        while (size > 0) {
            if (!wait_readable()) return false;
            const ssize_t n = ::read(fd_, p, size);
            if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
            if (n <= 0) return false;
            p += n;
            size -= size_t(n);
        }
        return true;
    }

    template <class T>
    bool read_sequence(std::vector<T>& items) {
        uint64_t count = 0;
        if (!read(&count, sizeof count)) return false;
        items.resize(count);
        return read(items.data(), count * sizeof(T));
    }
    bool read_string(std::string& text) {
        uint64_t count = 0;
        if (!read(&count, sizeof count)) return false;
        text.resize(count);
        return read(text.data(), count);
    }

    // Waits for the child to end (it has written all it will) and returns
    // its wait status.
    int wait() {
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
        pid_ = 0;
        return status;
    }

private:
    // The wall-clock limit only guards against a child that gets no CPU at
    // all (stopped, starved); the budget proper is CPU time, which a loaded
    // machine does not shrink.
    static constexpr double kWallFactor = 20, kWallReserve = 30;
    static constexpr int kPollMilliseconds = 10;  // how often the child's CPU time is looked at

    double cpu_seconds() const {
        timespec used{};
        if (cpu_clock_ == clockid_t(-1) || ::clock_gettime(cpu_clock_, &used) != 0) return 0;  // ended: see EOF
        return double(used.tv_sec) + 1e-9 * double(used.tv_nsec);
    }

    bool wait_readable() {
        for (;;) {
            over_wall_limit_ = Clock::now() >= wall_deadline_;
            if (over_wall_limit_ || cpu_seconds() >= cpu_budget_) return !(over_budget_ = true);
            pollfd ready{fd_, POLLIN, 0};
            const int n = ::poll(&ready, 1, kPollMilliseconds);
            if (n > 0) return true;
            if (n < 0 && errno != EINTR) return false;
        }
    }

    pid_t pid_;
    int fd_;
    double cpu_budget_;
    Clock::time_point wall_deadline_;
    clockid_t cpu_clock_ = -1;
    bool over_budget_ = false, over_wall_limit_ = false;
};

static bool read_arrays(DecoderProcess& child, DecodedDraco& out) {
    VertexArrays& v = out.arrays;
    uint64_t extra_sets = 0, dropped = 0;
    if (!(child.read_sequence(v.positions) && child.read_sequence(v.uvs) && child.read_sequence(v.normals) &&
          child.read_sequence(v.tangents) && child.read(&extra_sets, sizeof extra_sets)))
        return false;
    v.extra_uvs.resize(extra_sets);
    for (std::vector<double>& set : v.extra_uvs)
        if (!child.read_sequence(set)) return false;
    if (!child.read_sequence(v.triangles) || !child.read(&dropped, sizeof dropped)) return false;
    out.dropped.resize(dropped);
    for (std::string& line : out.dropped)
        if (!child.read_string(line)) return false;
    return true;
}

// What the data was, for messages: the whole file, or a glTF primitive's.
static std::string data_noun(const std::string& where, size_t bytes) {
    return where.empty() ? fmt::format("a file of {} bytes", bytes) : fmt::format("Draco data of {} bytes", bytes);
}

[[noreturn]] static void fail_over_budget(const DecoderProcess& child, const MeshReadOptions& options,
                                          const std::string& where, const DracoBudget& budget, size_t bytes) {
    if (child.over_wall_limit())
        fail(options,
             fmt::format("Draco: decoding exceeded its wall-clock limit of {:.1f} s for {}: the decoder got too little "
                         "CPU time (stopped, or the machine overloaded)",
                         child.wall_limit_seconds(), data_noun(where, bytes)),
             where);
    fail(options,
         fmt::format("Draco: decoding exceeded its budget of {:.1f} s of CPU time for {}: the file is damaged",
                     budget.seconds, data_noun(where, bytes)),
         where);
}

// The child ended without a complete reply.
[[noreturn]] static void fail_without_reply(const MeshReadOptions& options, const std::string& where, int status) {
    if (WIFSIGNALED(status))
        fail(options,
             fmt::format("Draco: the decoder crashed ({}): the file is damaged", ::strsignal(WTERMSIG(status))), where);
    throw Error(ExitStatus::Internal, options.name,
                fmt::format("Draco: the decoding process ended without a result (exit status {})",
                            WIFEXITED(status) ? WEXITSTATUS(status) : -1),
                where);
}

// Forks the child that decodes; returns its pid and the read end of its pipe.
static std::pair<pid_t, int> start_decoder(std::string_view bytes, const DracoSelector& select,
                                           const MeshReadOptions& options, const std::string& where,
                                           uint64_t memory) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw Error(ExitStatus::Internal, options.name,
                    fmt::format("cannot open a pipe to decode Draco data: {}", std::strerror(errno)), where);
    ::fcntl(fds[1], F_SETPIPE_SZ, 1 << 20);  // fewer, larger writes; the default size is fine too
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        run_child(fds[1], bytes, select, options, where, memory);
    }
    const int fork_errno = errno;
    ::close(fds[1]);
    if (pid < 0) {
        ::close(fds[0]);
        throw Error(ExitStatus::Internal, options.name,
                    fmt::format("cannot start a process to decode Draco data: {}", std::strerror(fork_errno)), where);
    }
    return {pid, fds[0]};
}

// Reads the child's reply into `out`; throws the Error it reports. False
// when the reply is incomplete (over budget, or the child died).
static bool read_reply(DecoderProcess& child, DecodedDraco& out, const MeshReadOptions& options,
                       const std::string& where, const DracoBudget& budget, size_t bytes) {
    char tag = 0;
    if (!child.read(&tag, 1)) return false;
    if (tag == kArrays) return read_arrays(child, out);
    if (tag == kOutOfMemory)
        fail(options,
             fmt::format("Draco: decoding exceeded its memory budget of {} MiB for {}: the file is damaged",
                         budget.memory_bytes >> 20, data_noun(where, bytes)),
             where);
    int32_t status = 0;
    std::string what, at;
    if (tag != kError || !child.read(&status, sizeof status) || !child.read_string(what) || !child.read_string(at))
        return false;
    throw Error(ExitStatus(status), options.name, what, at);
}

DecodedDraco decode_draco(std::string_view bytes, const DracoSelector& select, const MeshReadOptions& options,
                          const std::string& where, const DracoBudget& budget) {
    check_draco_header(bytes, options, where);
    const auto [pid, fd] = start_decoder(bytes, select, options, where, budget.memory_bytes);
    DecoderProcess child(pid, fd, budget.seconds);
    DecodedDraco result;
    const bool complete = read_reply(child, result, options, where, budget, bytes.size());
    if (child.over_budget()) fail_over_budget(child, options, where, budget, bytes.size());
    const int status = child.wait();
    if (!complete || !WIFEXITED(status) || WEXITSTATUS(status) != 0) fail_without_reply(options, where, status);
    return result;
}

}  // namespace meshtex::io
