// Progress bars, --progress=json lines, and stage timers.
#include <meshtex/cli.h>

#include <fmt/format.h>

#include <sys/ioctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace meshtex::cli {

using Clock = std::chrono::steady_clock;

static double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

static int terminal_width() {
    winsize size{};
    if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    return 80;
}

Progress::Progress(Program& program, std::string stage, size_t total, std::string file)
    : program_(program), stage_(std::move(stage)), file_(std::move(file)), total_(total), start_(Clock::now()),
      last_(start_) {
    std::lock_guard lock(program_.output_mutex_);
    const ProgressMode mode = program_.progress_mode();
    const bool shown = mode == ProgressMode::Json || (mode == ProgressMode::Bar && program_.verbosity() != Verbosity::Quiet);
    if (!shown || program_.progress_) return;
    reporting_ = true;
    program_.progress_ = this;
    if (mode == ProgressMode::Json) draw_locked();
    if (mode == ProgressMode::Bar) ticker_ = std::jthread([this](std::stop_token stop) { tick(stop); });
}

Progress::~Progress() {
    // Stopped before the end is drawn, so it cannot draw after the clear.
    if (ticker_.joinable()) {
        ticker_.request_stop();
        ticker_.join();
    }
    std::lock_guard lock(program_.output_mutex_);
    if (!reporting_) return;
    // The end, whatever was counted: fraction 1 (an unknown total becomes
    // what was done, and nothing counted, one unit).
    if (total_ == 0) total_ = std::max<size_t>(done_, 1);
    done_ = total_;
    update_locked(true);
    clear_locked();
    program_.progress_ = nullptr;
}

void Progress::advance(size_t amount) {
    std::lock_guard lock(program_.output_mutex_);
    done_ += amount;
    if (total_) done_ = std::min(done_, total_);
    update_locked(false);
}

void Progress::set(size_t done) {
    std::lock_guard lock(program_.output_mutex_);
    done_ = total_ ? std::min(done, total_) : done;
    update_locked(false);
}

void Progress::set(size_t done, size_t total) {
    std::lock_guard lock(program_.output_mutex_);
    total_ = total;
    done_ = total ? std::min(done, total) : done;
    update_locked(false);
}

ProgressSink Progress::sink() {
    return [this](size_t done, size_t total) { set(done, total); };
}

// Ten times a second, as update_locked allows: the elapsed time moves on
// even when the work in progress counts nothing.
void Progress::tick(std::stop_token stop) {
    std::unique_lock lock(program_.output_mutex_);
    while (!tick_.wait_for(lock, stop, std::chrono::milliseconds(100), [] { return false; }) &&
           !stop.stop_requested())
        update_locked(false);
}

void Progress::update_locked(bool final) {
    if (!reporting_) return;
    const auto now = Clock::now();
    if (!final) {
        // Short work never shows a bar; long work redraws at most 10 times a second.
        if (program_.progress_mode() == ProgressMode::Bar && now - start_ < std::chrono::milliseconds(500)) return;
        if (now - last_ < std::chrono::milliseconds(100)) return;
    } else if (program_.progress_mode() == ProgressMode::Bar) {
        return;   // the bar is cleared at the end, not drawn full
    }
    last_ = now;
    draw_locked();
}

void Progress::draw_locked() {
    const double elapsed = seconds_since(start_);
    std::string text;
    if (program_.progress_mode() == ProgressMode::Json) {
        if (printed_ && printed_done_ == done_ && printed_total_ == total_) return;   // nothing new
        printed_ = true;
        printed_done_ = done_;
        printed_total_ = total_;
        text = progress_json_line(program_.name(), stage_, file_, done_, total_, elapsed);
    } else {
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "\r" + std::string.
        text = "\r";
        text += progress_bar_line(program_.name(), stage_, done_, total_, elapsed, terminal_width());
        text += "\033[K";
        drawn_ = true;
    }
    std::fputs(text.c_str(), stderr);
    std::fflush(stderr);
}

void Progress::clear_locked() {
    if (!drawn_) return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    drawn_ = false;
}

void Program::print_line(const std::string& line) {
    std::lock_guard lock(output_mutex_);
    Progress* bar = progress_ && progress_->drawn_ ? progress_ : nullptr;
    if (bar) bar->clear_locked();
    std::fprintf(stderr, "%s\n", line.c_str());
    if (bar) bar->draw_locked();
    std::fflush(stderr);
}

// With the children waited for: Draco data is decoded in a child process
// (io/draco_decode.cpp), whose CPU time is the read stage's.
static double process_cpu_seconds() {
    auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
    double total = 0;
    for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
        rusage usage{};
        getrusage(who, &usage);
        total += seconds(usage.ru_utime) + seconds(usage.ru_stime);
    }
    return total;
}

Stage::Stage(Program& program, std::string name)
    : program_(program), name_(std::move(name)), wall_start_(Clock::now()), cpu_start_(process_cpu_seconds()) {}

Stage::~Stage() {
    double wall = seconds_since(wall_start_);
    double cpu = process_cpu_seconds() - cpu_start_;
    program_.report().set("/stages/" + name_ + "/wall_seconds", wall);
    program_.report().set("/stages/" + name_ + "/cpu_seconds", cpu);
    if (program_.verbosity() >= Verbosity::Debug)
        program_.print_line(fmt::format("{}: debug: stage {}: {:.3f} s wall, {:.3f} s cpu", program_.name(), name_,
                                        wall, cpu));
}

}  // namespace meshtex::cli
