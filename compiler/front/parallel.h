// Work spread over threads with results that do not depend on how many: each task writes
// only to its own slot, found by its index.
#pragma once

#include <cstddef>
#include <functional>

namespace weldc {

// Runs task(0 .. count-1) on `threads` threads. While it runs, `progress` (if any) is
// called every 100 ms on this thread.
void parallel_for(size_t count, int threads, const std::function<void(size_t)>& task,
                  const std::function<void()>& progress = {});

// The thread count a `-j 0` (or no -j) stands for: every core the machine has.
int threads_or_all(int threads);

}  // namespace weldc
