// Deterministic parallel loops over TBB. Chunk boundaries depend only on the
// count and the grain (simple_partitioner never splits below the grain and
// always splits down to it), so results never depend on the thread count.
#include <meshtex/core.h>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_for_each.h>
#include <tbb/task_arena.h>

#include <deque>
#include <mutex>
#include <utility>

namespace meshtex {

static int g_threads = 0;

void set_thread_count(int n) { g_threads = n > 0 ? n : 0; }

int thread_count() { return g_threads > 0 ? g_threads : tbb::info::default_concurrency(); }

namespace {

// Whether this thread is running a chunk of a parallel loop in the arena
// (chunks a loop runs on its caller alone do not count: a loop inside one
// is an outermost loop).
thread_local bool t_in_loop = false;

// The arena of the outermost loops, kept from one loop to the next (a fresh
// arena per loop costs a rendezvous with the workers every time) and made
// again when the thread count changes. More workers than cores only makes
// TBB warn; chunking, not the worker count, is what the results depend on.
// Never destroyed: at exit TBB may be gone before a static's destructor ran.
tbb::task_arena& outer_arena(int threads) {
    static std::mutex mutex;
    static tbb::task_arena* arena = nullptr;
    static int arena_threads = 0;
    const int workers = std::min(threads, tbb::info::default_concurrency());
    std::lock_guard lock(mutex);
    if (!arena || arena_threads != workers) {
        delete arena;
        arena = new tbb::task_arena(workers), arena_threads = workers;
    }
    return *arena;
}

// Marks this thread as running a chunk for as long as it lives.
class InLoop {
public:
    InLoop() : outer_(std::exchange(t_in_loop, true)) {}
    ~InLoop() { t_in_loop = outer_; }
    InLoop(const InLoop&) = delete;
    InLoop& operator=(const InLoop&) = delete;

private:
    bool outer_;
};

}  // namespace

void parallel_for(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body) {
    if (count == 0) return;
    if (grain == 0) grain = 1;
    size_t chunks = (count + grain - 1) / grain;
    auto run_chunk = [&](size_t i) { body(i * grain, std::min(count, (i + 1) * grain)); };
    int threads = thread_count();
    if (threads == 1 || chunks == 1) {
        for (size_t i = 0; i < chunks; ++i) run_chunk(i);
        return;
    }
    auto loop = [&] {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1),
                          [&](const tbb::blocked_range<size_t>& r) {
                              InLoop in_loop;
                              for (size_t i = r.begin(); i < r.end(); ++i) run_chunk(i);
                          },
                          tbb::simple_partitioner());
    };
    if (t_in_loop) {
        // A loop inside a chunk of another (a rule group's sort, a chart's
        // footprints) runs in the arena it is called from, so threads done
        // with their own chunks help with it. Isolated: while this thread
        // waits for it, it takes none of the outer loop's chunks, which
        // might wait on something this one holds (a std::call_once).
        tbb::this_task_arena::isolate(loop);
        return;
    }
    outer_arena(threads).execute(loop);
}

namespace {

using Task = std::function<void(TaskFeed&)>;

// One thread: the tasks in order, then the ones they added, first added first.
class SerialFeed final : public TaskFeed {
public:
    void add(Task task) override { queue_.push_back(std::move(task)); }
    void run(std::vector<Task> tasks) {
        queue_.assign(std::make_move_iterator(tasks.begin()), std::make_move_iterator(tasks.end()));
        while (!queue_.empty()) {
            Task task = std::move(queue_.front());
            queue_.pop_front();
            task(*this);
        }
    }

private:
    std::deque<Task> queue_;
};

class TbbFeed final : public TaskFeed {
public:
    explicit TbbFeed(tbb::feeder<Task>& feeder) : feeder_(feeder) {}
    void add(Task task) override { feeder_.add(std::move(task)); }

private:
    tbb::feeder<Task>& feeder_;
};

}  // namespace

void parallel_tasks(std::vector<Task> tasks) {
    if (thread_count() == 1) {
        SerialFeed().run(std::move(tasks));
        return;
    }
    auto loop = [&] {
        tbb::parallel_for_each(tasks.begin(), tasks.end(), [](Task& task, tbb::feeder<Task>& feeder) {
            InLoop in_loop;
            TbbFeed feed(feeder);
            task(feed);
        });
    };
    if (t_in_loop) tbb::this_task_arena::isolate(loop);
    else outer_arena(thread_count()).execute(loop);
}

void parallel_for(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body,
                  ProgressCounter& progress) {
    parallel_for(count, grain, [&](size_t begin, size_t end) {
        body(begin, end);
        progress.add(end - begin);
    });
}

}  // namespace meshtex
