// Deterministic parallel loops over TBB. Chunk boundaries depend only on the
// count and the grain (simple_partitioner never splits below the grain and
// always splits down to it), so results never depend on the thread count.
#include <meshtex/core.h>

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>


namespace meshtex {

static int g_threads = 0;

void set_thread_count(int n) { g_threads = n > 0 ? n : 0; }

int thread_count() { return g_threads > 0 ? g_threads : tbb::info::default_concurrency(); }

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
    // More workers than cores only makes TBB warn; chunking, not the worker
    // count, is what the results depend on.
    tbb::task_arena arena(std::min(threads, tbb::info::default_concurrency()));
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1),
                          [&](const tbb::blocked_range<size_t>& r) {
                              for (size_t i = r.begin(); i < r.end(); ++i) run_chunk(i);
                          },
                          tbb::simple_partitioner());
    });
}

void parallel_for(size_t count, size_t grain, const std::function<void(size_t, size_t)>& body,
                  ProgressCounter& progress) {
    parallel_for(count, grain, [&](size_t begin, size_t end) {
        body(begin, end);
        progress.add(end - begin);
    });
}

}  // namespace meshtex
