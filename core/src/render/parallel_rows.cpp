#include "sosvr/core/render/parallel_rows.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sosvr {

void parallelRows(int rows, int threads, const std::function<void(int)>& row, const std::function<void(double)>& progress) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(rows, 1));
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable finished;
  auto worker = [&] {
    for (int y; !failed && (y = next.fetch_add(1)) < rows;) {
      try {
        row(y);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
      if (done.fetch_add(1) + 1 == rows) {
        std::lock_guard lock(mutex);
        finished.notify_all();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  {
    std::unique_lock lock(mutex);
    while (done < rows && !failed) {
      finished.wait_for(lock, std::chrono::milliseconds(200));
      if (progress) progress(static_cast<double>(done) / rows);
    }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(1.0);
}

}  // namespace sosvr
