// Progress bars and stage timers.
#include <meshtex/cli.h>

#include <fmt/format.h>

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

namespace meshtex::cli {

using Clock = std::chrono::steady_clock;

Progress::Progress(const Program& program, std::string label, size_t total)
    : enabled_(program.progress_enabled() && program.verbosity() != Verbosity::Quiet),
      label_(std::move(label)),
      total_(total),
      start_(Clock::now()),
      last_draw_(start_),
      prefix_(program.name()) {}

Progress::~Progress() {
    if (drawn_) draw(true);
}

void Progress::advance(size_t amount) { set(done_ + amount); }

void Progress::set(size_t done) {
    done_ = std::min(done, total_);
    if (!enabled_) return;
    auto now = Clock::now();
    // Short work never shows a bar; long work redraws at most 10 times a second.
    if (now - start_ < std::chrono::milliseconds(500)) return;
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    draw(false);
}

void Progress::draw(bool final) {
    constexpr int kWidth = 30;
    double fraction = total_ ? double(done_) / double(total_) : 1.0;
    int filled = int(fraction * kWidth);
    std::string bar(size_t(filled), '#');
    bar.resize(kWidth, ' ');
    std::string line = fmt::format("\r{}: {} [{}] {:3d}%", prefix_, label_, bar, int(fraction * 100));
    if (final) line += "\n";
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
    drawn_ = true;
}

static double process_cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

Stage::Stage(Program& program, std::string name)
    : program_(program), name_(std::move(name)), wall_start_(Clock::now()), cpu_start_(process_cpu_seconds()) {}

Stage::~Stage() {
    double wall = std::chrono::duration<double>(Clock::now() - wall_start_).count();
    double cpu = process_cpu_seconds() - cpu_start_;
    program_.report().set("/stages/" + name_ + "/wall_seconds", wall);
    program_.report().set("/stages/" + name_ + "/cpu_seconds", cpu);
    if (program_.verbosity() >= Verbosity::Debug)
        std::fprintf(stderr, "%s: debug: stage %s: %.3f s wall, %.3f s cpu\n", program_.name().c_str(), name_.c_str(),
                     wall, cpu);
}

}  // namespace meshtex::cli
