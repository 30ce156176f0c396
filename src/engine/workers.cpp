// Workers: a pass is published with a generation number; each thread claims the tasks of its
// own run, then of the others', with their atomic counters until none is left. Waiting spins
// briefly (a pass of the step lasts microseconds), then sleeps on the atomic (futex), so idle
// threads cost nothing between runs.
#include "engine/workers.hpp"

#include <algorithm>

namespace rainslide::engine {
namespace {
constexpr int kSpins = 4000;
}  // namespace

Workers::Workers(int threads)
    : threads_(std::max(1, threads)),
      runs_(std::make_unique<Run[]>(static_cast<std::size_t>(threads_))) {
  pool_.reserve(static_cast<std::size_t>(threads_ - 1));
  for (int k = 1; k < threads_; ++k) pool_.emplace_back([this, k] { worker_loop(k); });
}

Workers::~Workers() {
  stop_.store(true);
  generation_.fetch_add(1);
  generation_.notify_all();
  for (auto& t : pool_) t.join();
}

void Workers::take_tasks(int self) {
  for (int k = 0; k < threads_; ++k) {  // its own run first, then the others' leftovers
    Run& run = runs_[static_cast<std::size_t>((self + k) % threads_)];
    for (int t = run.next.fetch_add(1); t < run.end; t = run.next.fetch_add(1)) task_(context_, t);
  }
}

void Workers::worker_loop(int self) {
  unsigned seen = 0;
  for (;;) {
    unsigned now = generation_.load(std::memory_order_acquire);
    for (int spin = 0; now == seen && spin < kSpins; ++spin) {
      std::this_thread::yield();
      now = generation_.load(std::memory_order_acquire);
    }
    if (now == seen) {
      generation_.wait(seen, std::memory_order_acquire);
      continue;
    }
    seen = now;
    if (stop_.load()) return;
    take_tasks(self);
    busy_.fetch_sub(1, std::memory_order_acq_rel);
    busy_.notify_one();
  }
}

void Workers::run_erased(int tasks, Task task, const void* context) {
  const std::lock_guard lock(turn_);
  task_ = task;
  context_ = context;
  for (int k = 0; k < threads_; ++k) {
    Run& run = runs_[static_cast<std::size_t>(k)];
    run.next.store(run_begin(tasks, k, threads_), std::memory_order_relaxed);
    run.end = run_begin(tasks, k + 1, threads_);
  }
  busy_.store(threads_ - 1, std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  take_tasks(0);
  // Every worker leaves the pass before the next one is published: none can still be reading
  // task_ or the runs when they change.
  for (int spin = 0;; ++spin) {
    const int left = busy_.load(std::memory_order_acquire);
    if (left == 0) break;
    if (spin < kSpins) std::this_thread::yield();
    else busy_.wait(left, std::memory_order_acquire);
  }
}

int threads_for(int requested, int particles) {
  if (requested > 0) return requested;
  if (particles < kThreadedParticles) return 1;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace rainslide::engine
