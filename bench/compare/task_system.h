// A small task system for the engines in bench-compare that take one (Box2D v3's b2WorldDef::enqueueTask and
// finishTask; Tumble's World::SetWorkerCount when it comes): `workers` - 1 std::threads plus the thread that steps
// the world, which runs queued tasks itself while it waits for one to finish. Engine-neutral: a task is a plain
// function and its context.
//
// Each Enqueue'd task runs exactly once, on some thread; the handle Enqueue returns stays valid until Finish returns
// for it. Tasks may wait for each other (v3's solver workers spin until its orchestrating task signals them), so
// every queued task must be able to start while others run: with `workers` threads in all and no more than
// `workers` tasks in flight that wait for each other, that holds, as for v3, which enqueues at most workerCount
// tasks per parallel section and runs the orchestrator on the calling thread as well.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace tumble::bench {

class TaskSystem {
  public:
    using Function = void(void* context);

    /// Slots for tasks in flight; v3 enqueues at most B2_MAX_TASKS (256) per step and finishes each in the step.
    static constexpr int capacity = 512;

    explicit TaskSystem(int workers);
    ~TaskSystem();
    TaskSystem(const TaskSystem&) = delete;
    TaskSystem& operator=(const TaskSystem&) = delete;

    /// Threads that run tasks, the calling thread included.
    int Workers() const { return static_cast<int>(m_threads.size()) + 1; }

    /// Queues `function(context)`; returns a handle for Finish.
    void* Enqueue(Function* function, void* context);
    /// Returns once the task of `handle` has run; runs queued tasks meanwhile.
    void Finish(void* handle);

  private:
    struct Task {
        Function* function = nullptr;
        void* context = nullptr;
        std::atomic<bool> done{true};
    };

    bool RunOne();     // pops and runs one queued task; false if none was queued
    void WorkerMain(); // the background threads

    std::array<Task, capacity> m_tasks;
    uint32_t m_next = 0; // next slot, from the stepping thread only
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::vector<Task*> m_queue; // queued, not yet started (guarded by m_mutex)
    std::atomic<int> m_queued{0};
    bool m_stop = false; // guarded by m_mutex
    std::vector<std::thread> m_threads;
};

} // namespace tumble::bench
