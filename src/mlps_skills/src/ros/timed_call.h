// A ROS service call with a wall-clock deadline. roscpp's ServiceClient::call blocks until the
// server answers, so a server that stopped answering (SIGSTOPped, a callback that hangs) would
// hang the caller and every cancel of its goal. The call runs on a thread of its own; past the
// deadline, or once `give_up` says so, the caller gets TimedOut and the thread finishes (or not)
// on its own copies.
#pragma once

#include <ros/service_client.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

namespace mlps_skills {

enum class CallOutcome { Answered, Failed, TimedOut };

template <class Service>
CallOutcome callWithin(ros::ServiceClient client, Service* srv, double timeout_s,
                       const std::function<bool()>& give_up) {
  struct Shared {
    std::mutex mutex;
    std::condition_variable done_cv;
    bool done = false;
    bool ok = false;
    Service srv;
  };
  auto shared = std::make_shared<Shared>();
  shared->srv = *srv;
  std::thread([client, shared]() mutable {
    Service local;
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      local = shared->srv;
    }
    const bool ok = client.call(local);
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->srv = local;
    shared->ok = ok;
    shared->done = true;
    shared->done_cv.notify_all();
  }).detach();
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<long long>(timeout_s * 1e6));
  std::unique_lock<std::mutex> lock(shared->mutex);
  while (!shared->done) {
    if (std::chrono::steady_clock::now() >= deadline || (give_up && give_up()))
      return CallOutcome::TimedOut;
    shared->done_cv.wait_for(lock, std::chrono::milliseconds(20));
  }
  if (!shared->ok) return CallOutcome::Failed;
  *srv = shared->srv;
  return CallOutcome::Answered;
}

}  // namespace mlps_skills
