#pragma once
// Long-lived worker threads for the module's calls: a call takes an idle
// worker or starts one, so N Python threads still run N solves at once.
// The threads are detached and the pool is never destroyed: at interpreter
// exit idle workers are blocked on the condition and end with the process.
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>

namespace kneering::python {

class WorkerPool {
 public:
  template <class F>
  auto submit(F work) -> std::future<std::invoke_result_t<F>> {
    using R = std::invoke_result_t<F>;
    auto task = std::make_shared<std::packaged_task<R()>>(std::move(work));
    std::future<R> result = task->get_future();
    const std::lock_guard lock(mutex_);
    jobs_.emplace_back([task] { (*task)(); });
    if (idle_ < static_cast<int>(jobs_.size()))
      std::thread([this] { serve(); }).detach();
    else
      wake_.notify_one();
    return result;
  }

 private:
  void serve() {
    std::unique_lock lock(mutex_);
    for (;;) {
      ++idle_;
      wake_.wait(lock, [this] { return !jobs_.empty(); });
      --idle_;
      std::function<void()> job = std::move(jobs_.front());
      jobs_.pop_front();
      lock.unlock();
      job();  // a packaged_task: what the work throws goes to its future
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  int idle_ = 0;
};

inline WorkerPool& worker_pool() {
  static auto* pool = new WorkerPool;  // never destroyed: detached workers use it to the end
  return *pool;
}

}  // namespace kneering::python
