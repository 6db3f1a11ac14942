#include "task_system.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tumble::bench {
namespace {

inline void Pause() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#else
    std::this_thread::yield();
#endif
}

// Idle workers spin this many rounds before they sleep: v3 calls several parallel sections per substep, each a
// few tens of microseconds, and a wake-up through the condition variable costs about as much. Short, because the
// machine is shared and a spinning thread takes a core from the others.
constexpr int spinRounds = 2000;

} // namespace

TaskSystem::TaskSystem(int workers) {
    m_queue.reserve(capacity);
    for (int i = 1; i < workers; ++i)
        m_threads.emplace_back([this] { WorkerMain(); });
}

TaskSystem::~TaskSystem() {
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_all();
    for (std::thread& t : m_threads)
        t.join();
}

void* TaskSystem::Enqueue(Function* function, void* context) {
    Task* task = &m_tasks[m_next % capacity];
    ++m_next;
    // A slot comes round again only `capacity` enqueues later, long after its task was finished.
    task->function = function;
    task->context = context;
    task->done.store(false, std::memory_order_relaxed);
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        m_queue.push_back(task);
        m_queued.fetch_add(1, std::memory_order_release);
    }
    m_wake.notify_one();
    return task;
}

bool TaskSystem::RunOne() {
    if (m_queued.load(std::memory_order_acquire) == 0) return false;
    Task* task = nullptr;
    {
        std::lock_guard<std::mutex> lock(m_mutex);
        if (m_queue.empty()) return false;
        // Oldest first: v3's orchestrating task is queued before the workers that wait for it.
        task = m_queue.front();
        m_queue.erase(m_queue.begin());
        m_queued.fetch_sub(1, std::memory_order_relaxed);
    }
    task->function(task->context);
    task->done.store(true, std::memory_order_release);
    return true;
}

void TaskSystem::Finish(void* handle) {
    Task* task = static_cast<Task*>(handle);
    int idle = 0;
    while (!task->done.load(std::memory_order_acquire)) {
        if (RunOne()) {
            idle = 0;
            continue;
        }
        if (++idle < spinRounds)
            Pause();
        else
            std::this_thread::yield();
    }
}

void TaskSystem::WorkerMain() {
    for (;;) {
        while (RunOne()) {
        }
        int idle = 0;
        while (m_queued.load(std::memory_order_acquire) == 0 && ++idle < spinRounds)
            Pause();
        if (m_queued.load(std::memory_order_acquire) > 0) continue;
        std::unique_lock<std::mutex> lock(m_mutex);
        m_wake.wait(lock, [this] { return m_stop || !m_queue.empty(); });
        if (m_stop && m_queue.empty()) return;
    }
}

} // namespace tumble::bench
