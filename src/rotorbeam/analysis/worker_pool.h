#pragma once
// A fixed set of threads that run the tasks submitted to it, in the order submitted, while the
// submitter goes on; the submitter counts the tasks completed (for its progress report) and
// waits for them all. A task's exception is kept and rethrown by Finish.

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rotorbeam {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();  ///< waits for the tasks submitted (their exceptions dropped), then joins
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void Submit(std::function<void()> task);
  /// The tasks completed so far.
  int Completed();
  /// Blocks until more than `seen` tasks have completed or every task submitted has; returns
  /// the tasks completed.
  int WaitForMore(int seen);
  /// Waits for every task submitted, then rethrows the first exception one threw.
  void Finish();

 private:
  void Work();

  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::deque<std::function<void()>> tasks_;
  int submitted_ = 0, completed_ = 0;
  bool closing_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

}  // namespace rotorbeam
