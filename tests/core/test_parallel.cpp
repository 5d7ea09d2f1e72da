// parallel_for and parallel_reduce: complete coverage, chunking fixed by the
// grain alone, and reductions bit-identical for any thread count.
#include <meshtex/core.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

namespace meshtex {
namespace {

const int thread_counts[] = {1, 2, 3, 8};

class Parallel : public testing::Test {
protected:
    void TearDown() override { set_thread_count(0); }
};

using Chunks = std::vector<std::pair<size_t, size_t>>;

Chunks expected_chunks(size_t count, size_t grain) {
    Chunks chunks;
    for (size_t begin = 0; begin < count; begin += grain) chunks.push_back({begin, std::min(count, begin + grain)});
    return chunks;
}

TEST_F(Parallel, ForCoversEveryIndexOnceInGrainSizedChunks) {
    for (int threads : thread_counts) {
        set_thread_count(threads);
        for (size_t count : {0, 1, 999, 1000, 1001, 12345}) {
            for (size_t grain : {1, 7, 1000, 100000}) {
                SCOPED_TRACE(testing::Message() << threads << " threads, count " << count << ", grain " << grain);
                std::vector<std::atomic<int>> hits(count);
                std::mutex mutex;
                Chunks chunks;
                parallel_for(count, grain, [&](size_t begin, size_t end) {
                    for (size_t i = begin; i < end; ++i) hits[i].fetch_add(1, std::memory_order_relaxed);
                    std::lock_guard lock(mutex);
                    chunks.push_back({begin, end});
                });
                size_t wrong = 0;
                for (const auto& h : hits) wrong += h.load() != 1;
                EXPECT_EQ(wrong, 0u);
                std::sort(chunks.begin(), chunks.end());
                EXPECT_EQ(chunks, expected_chunks(count, grain));
            }
        }
    }
}

TEST_F(Parallel, GrainZeroMeansOneItemPerChunk) {
    set_thread_count(2);
    std::atomic<size_t> calls = 0, items = 0;
    parallel_for(50, 0, [&](size_t begin, size_t end) {
        ++calls;
        items += end - begin;
    });
    EXPECT_EQ(calls.load(), 50u);
    EXPECT_EQ(items.load(), 50u);
}

TEST_F(Parallel, OneThreadRunsChunksInOrderOnTheCaller) {
    set_thread_count(1);
    Chunks chunks;
    bool on_caller = true;
    auto caller = std::this_thread::get_id();
    parallel_for(10, 3, [&](size_t begin, size_t end) {
        chunks.push_back({begin, end});
        on_caller = on_caller && std::this_thread::get_id() == caller;
    });
    EXPECT_EQ(chunks, expected_chunks(10, 3));
    EXPECT_TRUE(on_caller);
}

TEST_F(Parallel, ThreadCountIsSetOrDefaultsToTheMachine) {
    set_thread_count(3);
    EXPECT_EQ(thread_count(), 3);
    set_thread_count(0);
    int machine = thread_count();
    EXPECT_GE(machine, 1);
    set_thread_count(-4);
    EXPECT_EQ(thread_count(), machine);
}

// Values spread over 60 binary orders of magnitude with alternating signs, so
// that every regrouping of the sum rounds differently.
std::vector<double> order_sensitive_values(size_t count) {
    std::vector<double> values(count);
    for (size_t i = 0; i < count; ++i)
        values[i] = std::ldexp(1.0 + double(i % 7) / 7, int(i * 7919 % 61) - 30) * (i % 2 ? -1 : 1);
    return values;
}

TEST_F(Parallel, ReduceOfAFloatingPointSumIsBitIdenticalForAnyThreadCount) {
    const size_t count = 100003, grain = 1000;
    std::vector<double> values = order_sensitive_values(count);

    // Independent calculation: sum each chunk from zero, then the chunk sums in order.
    double expected = 0;
    for (auto [begin, end] : expected_chunks(count, grain)) {
        double chunk = 0;
        for (size_t i = begin; i < end; ++i) chunk += values[i];
        expected += chunk;
    }
    double left_to_right = 0;
    for (double v : values) left_to_right += v;
    ASSERT_NE(expected, left_to_right) << "the data must make the grouping visible";

    auto chunk_sum = [&](size_t begin, size_t end) {
        double sum = 0;
        for (size_t i = begin; i < end; ++i) sum += values[i];
        return sum;
    };
    for (int threads : thread_counts) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        double sum = parallel_reduce(count, grain, 0.0, chunk_sum, [](double a, double b) { return a + b; });
        EXPECT_EQ(std::bit_cast<uint64_t>(sum), std::bit_cast<uint64_t>(expected));
    }
}

TEST_F(Parallel, ReduceCombinesChunksInChunkOrder) {
    // String concatenation does not commute: any reordering shows.
    std::string expected = "^";
    for (auto [begin, end] : expected_chunks(1000, 37)) expected += std::to_string(begin) + "-" + std::to_string(end) + ",";
    for (int threads : thread_counts) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        std::string result = parallel_reduce(
            1000, 37, std::string("^"),
            [](size_t begin, size_t end) { return std::to_string(begin) + "-" + std::to_string(end) + ","; },
            [](std::string a, const std::string& b) { return a + b; });
        EXPECT_EQ(result, expected);
    }
}

TEST_F(Parallel, ReduceOfNothingIsTheIdentity) {
    bool called = false;
    int result = parallel_reduce(0, 10, 42, [&](size_t, size_t) { called = true; return 0; },
                                 [](int a, int b) { return a + b; });
    EXPECT_EQ(result, 42);
    EXPECT_FALSE(called);
}

// A loop inside a chunk of another runs in the same threads (parallel.cpp):
// its chunks are those of the grain, and a chunk that holds a lock while
// its inner loop runs does not deadlock against chunks that want the lock.
TEST_F(Parallel, NestedLoopsKeepTheirChunksAndFinishUnderALock) {
    for (int threads : thread_counts) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        std::vector<std::atomic<int>> hits(40 * 1000);
        std::once_flag once;
        std::mutex mutex;
        Chunks inner_chunks;
        parallel_for(40, 1, [&](size_t begin, size_t end) {
            for (size_t outer = begin; outer < end; ++outer) {
                // Every chunk needs what the first to get here computes, with
                // a loop of its own, under call_once.
                std::call_once(once, [&] { parallel_for(1000, 10, [](size_t, size_t) {}); });
                parallel_for(1000, 64, [&](size_t b, size_t e) {
                    for (size_t i = b; i < e; ++i) hits[outer * 1000 + i].fetch_add(1);
                    if (outer == 7) {
                        std::lock_guard lock(mutex);
                        inner_chunks.push_back({b, e});
                    }
                });
            }
        });
        size_t wrong = 0;
        for (const auto& h : hits) wrong += h.load() != 1;
        EXPECT_EQ(wrong, 0u);
        std::sort(inner_chunks.begin(), inner_chunks.end());
        EXPECT_EQ(inner_chunks, expected_chunks(1000, 64));
    }
}

// Tasks that add tasks: every one runs once, whatever the thread count; a
// halving tree of ranges, gathered and sorted, is the same for any.
TEST_F(Parallel, TasksRunEveryTaskTheyAdd) {
    std::vector<std::pair<size_t, size_t>> first;
    for (int threads : thread_counts) {
        SCOPED_TRACE(threads);
        set_thread_count(threads);
        std::mutex mutex;
        std::vector<std::pair<size_t, size_t>> leaves;
        std::function<void(size_t, size_t, TaskFeed&)> split = [&](size_t b, size_t e, TaskFeed& feed) {
            if (e - b <= 3) {
                std::lock_guard lock(mutex);
                leaves.push_back({b, e});
                return;
            }
            const size_t m = b + (e - b) / 2;
            feed.add([&, b, m](TaskFeed& next) { split(b, m, next); });
            feed.add([&, m, e](TaskFeed& next) { split(m, e, next); });
        };
        std::vector<std::function<void(TaskFeed&)>> tasks;
        for (size_t r = 0; r < 5; ++r) tasks.push_back([&, r](TaskFeed& feed) { split(r * 1000, (r + 1) * 1000, feed); });
        parallel_tasks(std::move(tasks));
        std::sort(leaves.begin(), leaves.end());
        size_t covered = 0;
        for (auto [b, e] : leaves) {
            EXPECT_EQ(b, covered);
            covered = e;
        }
        EXPECT_EQ(covered, 5000u);
        if (first.empty()) first = leaves;
        else EXPECT_EQ(leaves, first);
    }
}

TEST_F(Parallel, OneThreadRunsTasksOnTheCaller) {
    set_thread_count(1);
    const auto caller = std::this_thread::get_id();
    bool on_caller = true;
    int runs = 0;
    std::vector<std::function<void(TaskFeed&)>> tasks;
    tasks.push_back([&](TaskFeed& feed) {
        ++runs, on_caller = on_caller && std::this_thread::get_id() == caller;
        feed.add([&](TaskFeed&) { ++runs, on_caller = on_caller && std::this_thread::get_id() == caller; });
    });
    parallel_tasks(std::move(tasks));
    EXPECT_EQ(runs, 2);
    EXPECT_TRUE(on_caller);
}

}  // namespace
}  // namespace meshtex
