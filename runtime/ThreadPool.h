// The threads a context's draws are split across. The calling thread works
// too, as thread 0; a pool of one thread has no threads of its own. One job
// runs at a time: a second caller waits for the first to finish, and a task
// that runs a job of its own (a draw inside lvm_context_parallel_for) runs
// it on its own thread.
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

  // Calls task(i, thread) for every i below `tasks`, spread over the
  // threads, and returns when all have returned. `thread` is below
  // threads(), and no two tasks running at once have the same. Tasks must
  // not throw.
  using Task = std::function<void(size_t task, size_t thread)>;
  void run(size_t tasks, const Task& task);

 private:
  void work(size_t thread);
  void takeTasks(size_t thread);

  std::vector<std::thread> workers_;
  std::mutex jobMutex_;  // one job at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const Task* task_ = nullptr;
  size_t tasks_ = 0, next_ = 0, finished_ = 0;
  uint64_t generation_ = 0;
  bool stopping_ = false;
};

}  // namespace lanevm::runtime
