#include "slam/thread_pool.h"

namespace augmap {

ThreadPool::ThreadPool(int threads) {
    int n = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    if (n < 1) n = 1;
    for (int i = 1; i < n; ++i) m_workers.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    m_workers.clear();  // joins
}

void ThreadPool::runItems() {
    // Called with m_mutex NOT held; claims items one by one.
    for (;;) {
        std::size_t i;
        {
            std::lock_guard lock(m_mutex);
            if (m_next >= m_n) return;
            i = m_next++;
        }
        try {
            (*m_fn)(i);
        } catch (...) {
            std::lock_guard lock(m_mutex);
            if (!m_error) m_error = std::current_exception();
        }
        std::lock_guard lock(m_mutex);
        if (++m_finished == m_n) m_done.notify_all();
    }
}

void ThreadPool::workerLoop() {
    std::size_t seen = 0;
    for (;;) {
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop || m_generation != seen; });
            if (m_stop) return;
            seen = m_generation;
            ++m_active;
        }
        runItems();
        {
            std::lock_guard lock(m_mutex);
            if (--m_active == 0) m_done.notify_all();
        }
    }
}

void ThreadPool::parallelFor(std::size_t n, const std::function<void(std::size_t)>& fn) {
    if (n == 0) return;
    if (m_workers.empty() || n == 1) {
        for (std::size_t i = 0; i < n; ++i) fn(i);
        return;
    }
    {
        std::lock_guard lock(m_mutex);
        m_fn = &fn;
        m_n = n;
        m_next = 0;
        m_finished = 0;
        m_error = nullptr;
        ++m_generation;
    }
    m_wake.notify_all();
    runItems();
    std::exception_ptr err;
    {
        std::unique_lock lock(m_mutex);
        // Wait for all items and for every worker to leave runItems() (so m_fn stays valid).
        m_done.wait(lock, [&] { return m_finished == m_n && m_active == 0; });
        m_fn = nullptr;
        m_n = 0;
        err = m_error;
    }
    if (err) std::rethrow_exception(err);
}

}  // namespace augmap
