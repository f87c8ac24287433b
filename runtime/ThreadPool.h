// The threads a context's draws are split across. The calling thread works
// too, as worker 0; a pool of one thread has no threads of its own. One job
// runs at a time: a second caller waits for the first to finish.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lanevm::runtime {

class ThreadPool {
 public:
  explicit ThreadPool(size_t threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  size_t threads() const { return workers_.size() + 1; }

  // Calls task(i) for every i below `tasks`, spread over the threads, and
  // returns when all have returned. Tasks must not throw.
  void run(size_t tasks, const std::function<void(size_t task)>& task);

 private:
  void work();
  void takeTasks();

  std::vector<std::thread> workers_;
  std::mutex jobMutex_;  // one job at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(size_t)>* task_ = nullptr;
  size_t tasks_ = 0, next_ = 0, finished_ = 0;
  uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace lanevm::runtime
