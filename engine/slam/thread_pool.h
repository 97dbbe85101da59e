#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace augmap {

// A small fixed pool that runs parallel loops. The calling thread takes part, so a pool of
// size 1 runs everything inline. Not re-entrant: one parallelFor at a time.
class ThreadPool {
public:
    // `threads` workers in total including the caller; 0 = std::thread::hardware_concurrency().
    explicit ThreadPool(int threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return static_cast<int>(m_workers.size()) + 1; }
    // Calls fn(i) for every i in [0, n), spread over the pool; returns when all are done.
    // The first exception thrown by fn is rethrown here (the remaining items still run).
    void parallelFor(std::size_t n, const std::function<void(std::size_t)>& fn);

private:
    void workerLoop();
    void runItems();

    std::vector<std::jthread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake, m_done;
    const std::function<void(std::size_t)>* m_fn = nullptr;
    std::size_t m_n = 0, m_next = 0, m_finished = 0;
    std::size_t m_generation = 0;
    int m_active = 0;
    bool m_stop = false;
    std::exception_ptr m_error;
};

}  // namespace augmap
