#include "runtime/ThreadPool.h"

namespace lanevm::runtime {

namespace {
// The pool whose job this thread is in, and its thread number there.
thread_local const ThreadPool* currentPool = nullptr;
thread_local size_t currentThread = 0;
}  // namespace

ThreadPool::ThreadPool(size_t threads) {
  for (size_t i = 1; i < threads; ++i) workers_.emplace_back([this, i] { work(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

// Takes tasks until none is left; the lock is held only to take one.
void ThreadPool::takeTasks(size_t thread) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (next_ < tasks_) {
    const size_t task = next_++;
    const auto* fn = task_;
    lock.unlock();
    (*fn)(task, thread);
    lock.lock();
    if (++finished_ == tasks_) done_.notify_all();
  }
}

void ThreadPool::work(size_t thread) {
  currentPool = this;
  currentThread = thread;
  uint64_t seen = 0;
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    takeTasks(thread);
  }
}

void ThreadPool::run(size_t tasks, const Task& task) {
  if (tasks == 0) return;
  if (currentPool == this) {  // a task's own job: on its thread, which is its alone
    for (size_t i = 0; i < tasks; ++i) task(i, currentThread);
    return;
  }
  std::lock_guard<std::mutex> job(jobMutex_);
  currentPool = this;
  currentThread = 0;
  if (workers_.empty() || tasks == 1) {
    for (size_t i = 0; i < tasks; ++i) task(i, 0);
  } else {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      task_ = &task;
      tasks_ = tasks;
      next_ = 0;
      finished_ = 0;
      ++generation_;
    }
    wake_.notify_all();
    takeTasks(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return finished_ == tasks_; });
    task_ = nullptr;
    tasks_ = 0;
  }
  currentPool = nullptr;
}

}  // namespace lanevm::runtime
