// Service round trip to a running planner over one persistent connection: p50 / p99 of N calls
// of a request whose policy is cached, printed as Markdown. Run by bench/bench_planner_service.py,
// which starts the master and the node; waits at most 30 s for the service.
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "baxter_pivoting/PlanPivot.h"

namespace {
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size())) - 1)];
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_roundtrip_client", ros::init_options::AnonymousName);
  ros::NodeHandle nh;
  const int calls = argc > 1 ? std::atoi(argv[1]) : 1000;
  if (!ros::service::waitForService("/pivot/plan", ros::Duration(30.0))) {
    std::fprintf(stderr, "planner_roundtrip_client: /pivot/plan did not appear within 30 s\n");
    return 1;
  }
  ros::ServiceClient client = nh.serviceClient<baxter_pivoting::PlanPivot>("/pivot/plan", /*persistent=*/true);
  using Clock = std::chrono::steady_clock;
  // Repeated requests hit the planner's answer cache; `vary` gives every call a new (off-grid)
  // current angle, so only the policy is cached and the first step and the robust choice are
  // computed per call, as in the executor's attempts.
  struct Row {
    const char* what;
    double current, target, gravity;
    bool vary;
  } rows[] = {{"horizontal, 0 -> 0.52 (one step), same request", 0.0, 0.52, 0.0, false},
              {"horizontal, 0 -> 0.79 (two steps), same request", 0.0, 0.79, 0.0, false},
              {"g_p -9.81, 0 -> 0.52, same request", 0.0, 0.52, -9.81, false},
              {"horizontal, new current angle each call -> 0.79", 0.0, 0.79, 0.0, true},
              {"g_p -9.81, new current angle each call -> 0.79", 0.0, 0.79, -9.81, true}};
  std::printf("## Planner: /pivot/plan round trip\n\n");
  std::printf("C++ client, one persistent connection to the planner node on this machine (loopback), %d calls "
              "per row after the first (which builds the table and the policy), method dp. \"same request\" is answered "
              "from the planner's answer cache; \"new current angle\" (0..0.2 rad, off the grid) only from the "
              "cached policy: the first step (380 actions) and the robust choice are computed per call.\n\n", calls);
  std::printf("| request | first call (ms) | p50 (ms) | p99 (ms) | max (ms) |\n|---|---:|---:|---:|---:|\n");
  for (const Row& row : rows) {
    baxter_pivoting::PlanPivot srv;
    srv.request.current_angle = row.current;
    srv.request.target_angle = row.target;
    srv.request.gravity = row.gravity;
    auto t0 = Clock::now();
    if (!client.call(srv) || !srv.response.success) {
      std::fprintf(stderr, "planner_roundtrip_client: first call failed: %s\n", srv.response.message.c_str());
      return 1;
    }
    const double first = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    std::vector<double> ms;
    ms.reserve(calls);
    for (int i = 0; i < calls; ++i) {
      if (row.vary) srv.request.current_angle = row.current + 0.2 * (i + 1) / (calls + 1);
      t0 = Clock::now();
      if (!client.call(srv)) {
        std::fprintf(stderr, "planner_roundtrip_client: call %d failed\n", i);
        return 1;
      }
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::printf("| %s | %.2f | %.3f | %.3f | %.3f |\n", row.what, first, percentile(ms, 0.5), percentile(ms, 0.99),
                *std::max_element(ms.begin(), ms.end()));
  }
  return 0;
}
