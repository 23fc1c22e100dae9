// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The project's parallel loops, on oneTBB: independent items (scenario cases, coefficient
/// periods, the tanks and the sea of one coupled stage) spread over a bounded number of threads.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <memory>
#include <vector>

namespace svs {

/// The cores this process may use (its CPU affinity: `taskset -c 0` gives 1).
inline int availableCores() { return std::max(1, tbb::info::default_concurrency()); }

/// The threads parallelFor uses for `jobs` (≤ 0: one per core) and n items: at most n.
inline int parallelJobs(int jobs, std::size_t n) {
  const int wanted = jobs > 0 ? jobs : availableCores();
  return static_cast<int>(
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(wanted), n)));
}

/// Calls f(i) for every i in [0, n) on parallelJobs(jobs, n) threads, one item at a time per
/// thread (the items are long and uneven: no chunking). f must not throw: an exception would
/// cancel the items not yet started.
template <class F>
void parallelFor(std::size_t n, int jobs, const F& f) {
  if (n == 0) return;
  tbb::task_arena arena(parallelJobs(jobs, n));
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, 1),
        [&](const tbb::blocked_range<std::size_t>& r) {
          for (std::size_t i = r.begin(); i != r.end(); ++i) f(i);
        },
        tbb::simple_partitioner());
  });
}

/// A fixed set of threads for many short parallel sections (the stages of a time step, each a
/// fraction of a millisecond): the arena is made once. run(n, f) calls f(i) for every i in
/// [0, n) and returns when all are done; with one thread, in order on the calling thread. Every
/// item runs, even when another throws; then the exception of the lowest-numbered item that
/// threw is rethrown, so a caller sees what the serial loop would have thrown first. Items must
/// write disjoint data: their results are then the same for any number of threads.
class TaskRunner {
 public:
  /// threads ≤ 0: availableCores().
  explicit TaskRunner(int threads = 1)
      : threads_(threads > 0 ? threads : availableCores()),
        arena_(threads_ > 1 ? std::make_unique<tbb::task_arena>(threads_) : nullptr) {}
  int threads() const { return threads_; }

  template <class F>
  void run(std::size_t n, const F& f) {
    errors_.assign(n, nullptr);
    const auto item = [&](std::size_t i) {
      try {
        f(i);
      } catch (...) {
        errors_[i] = std::current_exception();
      }
    };
    if (arena_ == nullptr || n < 2) {
      for (std::size_t i = 0; i < n; ++i) item(i);
    } else {
      arena_->execute([&] {
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, n, 1),
            [&](const tbb::blocked_range<std::size_t>& r) {
              for (std::size_t i = r.begin(); i != r.end(); ++i) item(i);
            },
            tbb::simple_partitioner());
      });
    }
    for (const std::exception_ptr& e : errors_)
      if (e) std::rethrow_exception(e);
  }

 private:
  int threads_;
  std::unique_ptr<tbb::task_arena> arena_;
  std::vector<std::exception_ptr> errors_;
};

}  // namespace svs
