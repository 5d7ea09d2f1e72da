// ProgressCounter: finished work counted from any thread, reported to a
// ProgressSink at most once per thousandth of the total (and at the end), so
// a loop of a million chunks calls the sink a thousand times at most.
#include <meshtex/core.h>

namespace meshtex {

static constexpr size_t kSteps = 1000;

ProgressCounter::ProgressCounter(const ProgressSink& sink, size_t total)
    : sink_(sink ? &sink : nullptr), total_(total) {
    if (sink_) report(0);
}

ProgressCounter::~ProgressCounter() { finish(); }

void ProgressCounter::add(size_t amount) {
    if (!sink_) return;
    const size_t done = done_.fetch_add(amount, std::memory_order_relaxed) + amount;
    const size_t step = total_ ? std::min(done, total_) * kSteps / total_ : 0;
    size_t seen = step_.load(std::memory_order_relaxed);
    // Only the thread that moves the step on reports: the others go on working.
    while (step > seen)
        if (step_.compare_exchange_weak(seen, step, std::memory_order_relaxed)) return report(done);
}

void ProgressCounter::finish() {
    if (!sink_) return;
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    if (reported_ == total_ && total_ > 0) return;   // the last chunk reported the end
    reported_ = total_;
    (*sink_)(total_, total_);
}

void ProgressCounter::report(size_t done) {
    std::lock_guard lock(mutex_);
    done = std::min(done, total_);
    // Two threads that moved the step on may arrive out of order.
    if (finished_ || (done <= reported_ && done != 0)) return;
    reported_ = done;
    (*sink_)(done, total_);
}

}  // namespace meshtex
