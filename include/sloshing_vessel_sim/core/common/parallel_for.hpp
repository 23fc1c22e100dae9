// Copyright 2026 The sloshing_vessel_sim authors. BSD-3-Clause.
/// @file
/// The project's one parallel loop, on oneTBB: independent items (scenario cases, coefficient
/// periods) spread over a bounded number of threads.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>
#include <thread>

namespace svs {

/// The threads parallelFor uses for `jobs` (≤ 0: one per core) and n items: at most n.
inline int parallelJobs(int jobs, std::size_t n) {
  const int wanted =
      jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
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

}  // namespace svs
