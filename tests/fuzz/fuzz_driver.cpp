// The portable fuzz driver: a main() for any fuzz target, so the targets
// run under GCC and in every CTest run, where libFuzzer (clang only) is not
// available. It reads every seed of the target's corpus (each must be
// accepted: a rejected seed means the corpus no longer reaches past the
// reader's first checks), then N mutated inputs (mutator.h), each within a
// time limit. A finding (an escaping exception, a crash, a sanitizer
// report, an input over the time limit) writes the input to a file and
// fails the run; the file replays alone: `meshtex-fuzz-TARGET FILE`.
// libFuzzer's coverage guidance finds deeper bugs; this finds the shallow
// ones on every commit. docs/fuzzing.md says when to use which.
#include "fuzz_target.h"
#include "mutator.h"
#include "seed_corpus.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#ifndef MESHTEX_FUZZ_TARGET
#error "MESHTEX_FUZZ_TARGET names the target's seed corpus (tests/fuzz/CMakeLists.txt)"
#endif

// Set by AddressSanitizer and UndefinedBehaviorSanitizer when linked in:
// called after their report, before the process dies (as libFuzzer uses it).
extern "C" void __sanitizer_set_death_callback(void (*callback)()) __attribute__((weak));

namespace {

constexpr const char* kTarget = MESHTEX_FUZZ_TARGET;

struct Options {
    long iterations = 1000;
    double seconds = 0;           // 0: no limit besides the iterations
    uint64_t seed = 1;
    double time_limit = 2;        // seconds one input may take
    bool slow_is_known = false;   // inputs over time_limit are reported, not failed
    std::string findings = ".";
    int threads = 0;
    std::vector<std::string> files;
};

[[noreturn]] void usage(const char* problem) {
    std::fprintf(stderr,
                 "meshtex-fuzz-%s: error: %s\n"
                 "usage: meshtex-fuzz-%s [options] [FILE...]\n"
                 "  FILE...          run these inputs once each (replays a finding) instead of the corpus\n"
                 "  --iterations N   mutated inputs to run after the seeds (default 1000)\n"
                 "  --seconds S      also stop after S seconds (default 0: no limit)\n"
                 "  --seed S         seed of the mutations (default 1); same seed, same inputs\n"
                 "  --time-limit S   seconds one input may take before it is a finding (default 2)\n"
                 "  --slow-is-known  report inputs over the time limit without failing; a hang is\n"
                 "                   still cut, at 30 times the limit\n"
                 "  --findings DIR   where failing inputs are written (default .)\n"
                 "  --threads N      threads for the readers (default 0: all cores)\n",
                 kTarget, problem, kTarget);
    std::exit(2);
}

Options parse(int argc, char** argv) {
    Options options;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage(("missing value after " + flag).c_str());
            return argv[++i];
        };
        try {
            if (flag == "--iterations") options.iterations = std::stol(value());
            else if (flag == "--seconds") options.seconds = std::stod(value());
            else if (flag == "--seed") options.seed = std::stoull(value());
            else if (flag == "--time-limit") options.time_limit = std::stod(value());
            else if (flag == "--slow-is-known") options.slow_is_known = true;
            else if (flag == "--findings") options.findings = value();
            else if (flag == "--threads") options.threads = std::stoi(value());
            else if (flag.starts_with("--")) usage(("unknown flag " + flag).c_str());
            else options.files.push_back(flag);
        } catch (const std::logic_error&) {
            usage(("bad value for " + flag).c_str());
        }
    }
    if (options.time_limit <= 0) usage("--time-limit must be positive");
    return options;
}

// What the crash and timeout handlers need, set before each input: the
// handlers may only make async-signal-safe calls, so the paths are
// formatted in advance.
struct CurrentInput {
    const char* data = nullptr;
    size_t size = 0;
    char crash_path[4096] = "";
    char hang_path[4096] = "";
    volatile sig_atomic_t reported = 0;
} current;

void write_all(int fd, const char* data, size_t size) {
    while (size > 0) {
        const ssize_t n = write(fd, data, size);
        if (n <= 0) return;
        data += n;
        size -= size_t(n);
    }
}

void say(const char* text) { write_all(STDERR_FILENO, text, std::strlen(text)); }

// Async-signal-safe: keeps the input being run in `path`.
void keep_current_input(const char* path, const char* what) {
    if (current.reported) return;
    current.reported = 1;
    const int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
        write_all(fd, current.data, current.size);
        close(fd);
    }
    say("meshtex-fuzz: finding: ");
    say(what);
    say("; input written to ");
    say(path);
    say("\n");
}

void on_death() { keep_current_input(current.crash_path, "the input crashed the reader"); }

void on_crash_signal(int signal) {
    keep_current_input(current.crash_path, "the input crashed the reader");
    ::signal(signal, SIG_DFL);
    raise(signal);
}

void on_alarm(int) {
    keep_current_input(current.hang_path, "the input ran past the time limit (a hang)");
    _exit(1);
}

void install_handlers() {
    if (__sanitizer_set_death_callback) {
        __sanitizer_set_death_callback(on_death);   // the sanitizers keep their own handlers
    } else {
        for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) signal(s, on_crash_signal);
    }
    signal(SIGABRT, on_crash_signal);   // asserts, std::terminate: no sanitizer reports these
    signal(SIGALRM, on_alarm);
}

void arm_timer(double seconds) {
    itimerval timer{};
    timer.it_value.tv_sec = time_t(seconds);
    timer.it_value.tv_usec = suseconds_t((seconds - double(time_t(seconds))) * 1e6);
    setitimer(ITIMER_REAL, &timer, nullptr);
}

class Run {
public:
    explicit Run(const Options& options) : options_(options) {}

    // Runs one input; false on a finding that fails the run. `label`
    // ("seed-3", "iteration-57", a file name) names its files.
    bool input(const std::string& bytes, const std::string& label, const std::string& context) {
        current.data = bytes.data();
        current.size = bytes.size();
        std::snprintf(current.crash_path, sizeof current.crash_path, "%s/%s-crash-%s", options_.findings.c_str(),
                      kTarget, label.c_str());
        std::snprintf(current.hang_path, sizeof current.hang_path, "%s/%s-hang-%s", options_.findings.c_str(),
                      kTarget, label.c_str());
        arm_timer(options_.slow_is_known ? 30 * options_.time_limit : options_.time_limit);
        const auto start = std::chrono::steady_clock::now();
        std::string escaped;
        bool read = false;
        try {
            read = meshtex::fuzz::read_input(bytes);
        } catch (const std::exception& e) {
            escaped = e.what();
        } catch (...) {
            escaped = "an exception of unknown type";
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        arm_timer(0);
        ++count_;
        (read ? accepted_ : rejected_) += 1;
        last_accepted_ = read;
        if (seconds > slowest_) {
            slowest_ = seconds;
            slowest_label_ = label;
        }
        if (!escaped.empty()) return finding("exception", label, bytes, context, escaped);
        if (seconds > options_.time_limit) {
            const std::string what = std::to_string(seconds) + " s, over the " + std::to_string(options_.time_limit) +
                                     " s limit";
            if (!options_.slow_is_known) return finding("slow", label, bytes, context, what);
            ++known_slow_;
            report("known issue (--slow-is-known)", "slow", label, bytes, context, what);
        }
        return true;
    }

    bool last_accepted() const { return last_accepted_; }

    bool seed_rejected(size_t index, const std::string& bytes) {
        return finding("rejected-seed", "seed-" + std::to_string(index), bytes, "the unmutated seed",
                       "the reader rejects a seed: the corpus (seed_corpus.cpp) no longer reaches past its checks");
    }

    void summary(double seconds) const {
        std::fprintf(stderr,
                     "meshtex-fuzz-%s: %ld inputs, %ld accepted, %ld rejected, %ld known slow; slowest %.3f s (%s); "
                     "%.1f s in all\n",
                     kTarget, count_, accepted_, rejected_, known_slow_, slowest_, slowest_label_.c_str(), seconds);
    }

private:
    bool finding(const char* kind, const std::string& label, const std::string& bytes, const std::string& context,
                 const std::string& what) {
        report("finding", kind, label, bytes, context, what);
        return false;
    }

    void report(const char* severity, const char* kind, const std::string& label, const std::string& bytes,
                const std::string& context, const std::string& what) const {
        const std::string path = options_.findings + "/" + kTarget + "-" + kind + "-" + label;
        std::ofstream(path, std::ios::binary) << bytes;
        std::fprintf(stderr, "meshtex-fuzz-%s: %s: %s (%s): %s; input written to %s; replay: meshtex-fuzz-%s %s\n",
                     kTarget, severity, label.c_str(), context.c_str(), what.c_str(), path.c_str(), kTarget,
                     path.c_str());
    }

    const Options& options_;
    long count_ = 0, accepted_ = 0, rejected_ = 0, known_slow_ = 0;
    double slowest_ = 0;
    bool last_accepted_ = false;
    std::string slowest_label_ = "-";
};

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        std::fprintf(stderr, "meshtex-fuzz-%s: error: %s: cannot be read\n", kTarget, path.c_str());
        std::exit(3);
    }
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string joined(const std::vector<std::string>& steps) {
    std::string out;
    for (const std::string& step : steps) out += (out.empty() ? "" : ", ") + step;
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    const Options options = parse(argc, argv);
    if (options.threads > 0) meshtex::set_thread_count(options.threads);
    install_handlers();
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    Run run(options);
    bool clean = true;
    if (!options.files.empty()) {
        for (const std::string& path : options.files) {
            const std::string name = path.substr(path.rfind('/') + 1);
            clean = run.input(slurp(path), "replay-" + name, path) && clean;
        }
        run.summary(elapsed());
        return clean ? 0 : 1;
    }
    const std::vector<std::string> corpus = meshtex::fuzz::seed_corpus(kTarget);
    for (size_t k = 0; k < corpus.size() && clean; ++k) {
        const std::string label = "seed-" + std::to_string(k);
        clean = run.input(corpus[k], label, "the unmutated seed");
        if (clean && !run.last_accepted()) clean = run.seed_rejected(k, corpus[k]);
    }
    for (long i = 0; i < options.iterations && clean; ++i) {
        if (options.seconds > 0 && elapsed() > options.seconds) break;
        const meshtex::fuzz::MutatedInput input = meshtex::fuzz::mutated_input(corpus, options.seed, uint64_t(i));
        const std::string context = "run seed " + std::to_string(options.seed) + ", seed " +
                                    std::to_string(input.seed_index) + ": " + joined(input.steps);
        clean = run.input(input.bytes, "iteration-" + std::to_string(i), context);
    }
    run.summary(elapsed());
    return clean ? 0 : 1;
}
