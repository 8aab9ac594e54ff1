#include "rotorbeam/analysis/worker_pool.h"

#include <utility>

namespace rotorbeam {

WorkerPool::WorkerPool(int threads) {
  for (int k = 0; k < threads; ++k) threads_.emplace_back([this] { Work(); });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  work_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::Submit(std::function<void()> task) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
    ++submitted_;
  }
  work_.notify_one();
}

int WorkerPool::Completed() {
  const std::lock_guard<std::mutex> lock(mutex_);
  return completed_;
}

int WorkerPool::WaitForMore(int seen) {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return completed_ > seen || completed_ == submitted_; });
  return completed_;
}

void WorkerPool::Finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return completed_ == submitted_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void WorkerPool::Work() {
  for (;;) {
    std::function<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_.wait(lock, [&] { return !tasks_.empty() || closing_; });
      if (tasks_.empty()) return;  // closing, nothing left
      task = std::move(tasks_.front());
      tasks_.pop_front();
    }
    std::exception_ptr error;
    try {
      task();
    } catch (...) {
      error = std::current_exception();
    }
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      ++completed_;
      if (error && !error_) error_ = error;
    }
    done_.notify_all();
  }
}

}  // namespace rotorbeam
