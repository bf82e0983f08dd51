// The executor's parameters have one source: config/executor.yaml. With that file alone loaded as
// this node's private parameters (executor_node_params.test), the executor's loader must read every
// key in it and find every key it reads there; a misspelt key is refused naming it, and a missing
// one names itself. Also checks that the settings carry the yaml's numbers, for the keys whose
// code defaults once disagreed with it (default_tolerance, the plan/estimate/reset timeouts).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "../../src/nodes/executor/executor_settings.h"
#include "baxter_pivoting/ros/params.h"
#include "node_params_test.h"

namespace baxter_pivoting {
namespace {
using test::expectLoadRefusedNaming;
using test::expectMisspeltKeyRefused;
using test::expectYamlIsTheOnlySource;
using test::yamlParam;
using test::yamlValue;

TEST(ExecutorParams, EveryYamlKeyIsReadAndEveryReadKeyIsInTheYaml) {
  ros::NodeHandle shared("/pivot");
  const ExecutorSettings s =
      expectYamlIsTheOnlySource([&](ParamReader& r) { return loadExecutorSettings(shared, r); }, 32u);

  EXPECT_DOUBLE_EQ(s.default_tolerance, yamlValue("default_tolerance"));
  EXPECT_DOUBLE_EQ(s.timeouts.plan, yamlValue("timeouts/plan"));
  EXPECT_DOUBLE_EQ(s.timeouts.estimate, yamlValue("timeouts/estimate"));
  EXPECT_DOUBLE_EQ(s.timeouts.reset, yamlValue("timeouts/reset"));
  EXPECT_DOUBLE_EQ(s.late_step, yamlValue("stage1/late_step"));
  EXPECT_DOUBLE_EQ(s.gripper_timing.speed, test::sharedValue("gripper/speed"));
  EXPECT_DOUBLE_EQ(s.limits.max_target, test::sharedValue("grid/states/max"));
}

TEST(ExecutorParams, AMisspeltKeyIsRefusedNamingIt) {
  ros::NodeHandle shared("/pivot");
  expectMisspeltKeyRefused([&](ParamReader& r) { return loadExecutorSettings(shared, r); }, "stage1/late_stpe", 0.004);
}

TEST(ExecutorParams, AMissingKeyNamesItself) {
  ros::NodeHandle shared("/pivot"), own("~");
  const double plan = yamlValue("timeouts/plan");
  own.deleteParam("timeouts/plan");
  expectLoadRefusedNaming([&](ParamReader& r) { return loadExecutorSettings(shared, r); }, "timeouts/plan");
  own.setParam("timeouts/plan", plan);
}

TEST(ParamReader, AReadKeyCoversTheKeysBelowItAndAllowedKeysAreKnown) {
  ros::NodeHandle own("/reader_check");  // outside the executor keys' namespace
  own.setParam("group/a", 1.0);
  own.setParam("group/b", 2.0);
  own.setParam("other", 3.0);
  own.setParam("grouping", 4.0);  // shares a prefix with "group", is not below it
  ParamReader reader(own);
  reader.require<XmlRpc::XmlRpcValue>("group");
  reader.allow("other");
  ASSERT_EQ(reader.unknownKeys().size(), 1u);
  EXPECT_EQ(reader.unknownKeys()[0], "grouping");
  EXPECT_DOUBLE_EQ(reader.optional<double>("missing", 7.0), 7.0);
  EXPECT_EQ(reader.fallbacksUsed().count("missing"), 1u);
  ros::NodeHandle("/").deleteParam("reader_check");
}

// The table helpers the loaders use: every row read into its field, the bad row named.
TEST(ParamReader, TablesReadEveryRowAndNameTheBadOne) {
  ros::NodeHandle own("/reader_tables");
  own.setParam("a", 0.5);
  own.setParam("g/b", 2.0);
  own.setParam("n", 3);
  own.setParam("word", std::string("x"));
  ParamReader reader(own);
  double a = NAN, b = NAN;
  reader.inRangeAll({{"a", &a, 0.0, 1.0}, {"g/b", &b, 0.0, 5.0}});
  EXPECT_EQ(a, 0.5);
  EXPECT_EQ(b, 2.0);
  int n = 0;
  reader.requireAll<int>({{"n", &n}});
  EXPECT_EQ(n, 3);
  EXPECT_EQ(reader.keysRead().count("g/b"), 1u);
  auto expectNamed = [](const std::function<void()>& f, const std::string& needle) {
    try {
      f();
      ADD_FAILURE() << "no error naming " << needle;
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectNamed([&] { reader.inRangeAll({{"a", &a, 0.0, 1.0}, {"g/b", &b, 0.0, 1.0}}); }, "/reader_tables/g/b");
  expectNamed([&] { reader.requireAll<double>({{"missing", &a}}); }, "/reader_tables/missing");
  const auto onlyY = [](const std::string& text) {
    if (text != "y") throw std::invalid_argument("not y");
    return 1;
  };
  expectNamed([&] { reader.parsed("word", onlyY); }, "/reader_tables/word: not y");
  own.setParam("word", std::string("y"));
  EXPECT_EQ(reader.parsed("word", onlyY), 1);
  struct Checked {
    double x;
    void validate() const {
      if (x < 0.0) throw std::invalid_argument("x < 0");
    }
  };
  EXPECT_EQ(validated(own, "checked", Checked{2.0}).x, 2.0);
  expectNamed([&] { validated(own, "checked", Checked{-1.0}); }, "parameter /reader_tables/checked: x < 0");
  ros::NodeHandle("/").deleteParam("reader_tables");
}

// config/schema.yaml's ranges are the loader's: every private key and every shared one it reads is
// refused just outside its range, naming the key.
TEST(ExecutorParams, EverySchemaRangeIsTheLoaders) {
  ros::NodeHandle shared("/pivot");
  const std::size_t checked = test::expectSchemaRangesEnforced(
      [&](ParamReader& r) { return loadExecutorSettings(shared, r); }, "/pivot/executor",
      {"tool/radius", "release/stop_deceleration", "gripper/closed_distance", "gripper/metres_per_percent",
       "gripper/latency", "gripper/speed", "gripper/grip_percent", "max_contact_loss", "grid/states/max"});
  EXPECT_GE(checked, 40u);
}

}  // namespace
}  // namespace baxter_pivoting

int main(int argc, char** argv) {
  return baxter_pivoting::test::runNodeParamsTests(argc, argv, "executor_params");
}
