#include "sweep_dispatch.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

namespace msim {

void dispatch(const std::vector<long>& todo, int threads, const std::function<RunRow(long)>& work,
              RemoteWorkers* remote, const std::function<void(RunRow&&)>& on_row) {
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next_index = 0;
  bool stop = false;
  std::deque<RunRow> done;
  std::exception_ptr error;
  int running = threads;

  auto next = [&]() -> std::optional<long> {  // with `mutex` held
    if (stop || next_index == todo.size()) return std::nullopt;
    return todo[next_index++];
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      std::unique_lock lock(mutex);
      while (const std::optional<long> id = next()) {
        lock.unlock();
        try {
          RunRow row = work(*id);
          lock.lock();
          done.push_back(std::move(row));
        } catch (...) {
          lock.lock();
          if (!error) error = std::current_exception();
          stop = true;
        }
        changed.notify_all();
      }
      --running;
      changed.notify_all();
    });

  auto fail = [&](std::exception_ptr e) {
    if (!error) error = e;
    stop = true;
  };
  std::unique_lock lock(mutex);
  while (true) {
    while (!done.empty()) {
      RunRow row = std::move(done.front());
      done.pop_front();
      lock.unlock();
      try {
        if (!error) on_row(std::move(row));
      } catch (...) {
        lock.lock();
        fail(std::current_exception());
        lock.unlock();
      }
      lock.lock();
    }
    bool remote_busy = false;
    if (remote && !remote->all_stopped()) {
      lock.unlock();
      try {
        remote->poll(
            [&]() {
              std::lock_guard guard(mutex);
              return next();
            },
            [&](RunRow&& row) {
              if (!error) on_row(std::move(row));
            });
      } catch (...) {
        lock.lock();
        fail(std::current_exception());
        break;  // the remote workers cannot be brought back in order: the caller aborts them
      }
      lock.lock();
      remote_busy = !remote->all_stopped();
    }
    if (running == 0 && done.empty() && !remote_busy) break;
    // Threads here wake this one; remote workers are polled every 0.2 ms.
    if (remote_busy)
      changed.wait_for(lock, std::chrono::microseconds(200));
    else
      changed.wait(lock, [&] { return !done.empty() || running == 0; });
  }
  stop = true;
  lock.unlock();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace msim
