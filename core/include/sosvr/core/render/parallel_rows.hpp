#pragma once
// Splits row-wise work over threads: rows are handed out one at a time, so uneven rows (sky versus geometry) balance.
#include <functional>

namespace sosvr {

/// Runs `row(y)` for every y in [0, rows) on `threads` threads (0: one per hardware thread) and calls `progress`
/// with the finished fraction from the calling thread. An exception in any row stops the work and is rethrown.
void parallelRows(int rows, int threads, const std::function<void(int)>& row,
                  const std::function<void(double)>& progress = {});

}  // namespace sosvr
