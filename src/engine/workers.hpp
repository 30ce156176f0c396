// A fixed set of threads that run the independent tasks of one pass of the step (a strip of
// cells, a block of particles). The caller takes part, so Workers(1) has no thread at all.
// Thread k first runs the k-th of T equal runs of consecutive tasks, so a pass over the same
// tasks runs each where the last one did (its data still in that core's cache), then helps
// with what is left of the others. Which thread ran a task is still left to chance: callers
// make every task write only its own data and combine the tasks' results in task order, so the
// bits never depend on the count.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace rainslide::engine {

class Workers {
 public:
  // threads >= 1 (the caller counts as one).
  explicit Workers(int threads);
  ~Workers();
  Workers(const Workers&) = delete;
  Workers& operator=(const Workers&) = delete;

  [[nodiscard]] int threads() const { return threads_; }

  // Calls fn(task) for every task in [0, tasks), spread over the threads; returns when all are
  // done. Callers from several threads at once take turns.
  template <class Fn>
  void run(int tasks, Fn&& fn) {
    if (tasks <= 0) return;
    if (threads_ == 1 || tasks == 1) {
      for (int t = 0; t < tasks; ++t) fn(t);
      return;
    }
    using F = std::remove_reference_t<Fn>;
    run_erased(
        tasks, [](const void* f, int t) { (*static_cast<F*>(const_cast<void*>(f)))(t); },
        static_cast<const void*>(&fn));
  }

 private:
  using Task = void (*)(const void*, int);
  void run_erased(int tasks, Task task, const void* context);
  void worker_loop(int self);
  void take_tasks(int self);

  int threads_;
  std::mutex turn_;  // one pass at a time
  std::vector<std::thread> pool_;
  // The pass being run: published by bumping generation_, which the workers wait on.
  Task task_ = nullptr;
  const void* context_ = nullptr;
  // Per thread: the next task of its own run and the end of that run (a line each: the
  // threads claim from them at once).
  struct alignas(64) Run {
    std::atomic<int> next{0};
    int end = 0;
  };
  std::unique_ptr<Run[]> runs_;
  std::atomic<int> busy_{0};        // workers still inside the current pass
  std::atomic<unsigned> generation_{0};
  std::atomic<bool> stop_{false};
};

// Where the k-th of `parts` runs of [0, count) as equal as can be begins (k = parts: count).
[[nodiscard]] inline int run_begin(int count, int k, int parts) {
  return static_cast<int>(static_cast<std::int64_t>(count) * k / parts);
}

// Threads for n particles when asked for `requested` (0: automatic): the machine's cores from
// kThreadedParticles particles up, one below (where a pass is too short to share).
inline constexpr int kThreadedParticles = 10000;
[[nodiscard]] int threads_for(int requested, int particles);

}  // namespace rainslide::engine
