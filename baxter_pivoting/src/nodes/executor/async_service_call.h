// roscpp's ServiceClient::call blocks without a timeout. The executor must never hang on a
// planner, estimator or tag node that stops answering, and must keep watching for a cancel while
// it waits, so each call runs on its own thread and the goal thread polls the future.
// A server that never answers leaves only that detached thread behind (it ends with the node).
#pragma once

#include <ros/ros.h>

#include <chrono>
#include <future>
#include <memory>
#include <thread>
#include <utility>

namespace baxter_pivoting {

template <typename Service>
struct ServiceOutcome {
  bool called = false;  ///< the call reached the server and it answered
  Service service;      ///< request and response
};

template <typename Service>
std::shared_future<ServiceOutcome<Service>> startServiceCall(ros::ServiceClient client, const Service& request) {
  auto promise = std::make_shared<std::promise<ServiceOutcome<Service>>>();
  auto future = promise->get_future().share();
  std::thread([client, request, promise]() mutable {
    ServiceOutcome<Service> outcome;
    outcome.service = request;
    outcome.called = client.call(outcome.service);
    promise->set_value(std::move(outcome));
  }).detach();
  return future;
}

}  // namespace baxter_pivoting
