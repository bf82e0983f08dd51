// The flat JSON parser of gripper command arguments (sim/flat_json.h).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "baxter_pivoting/sim/flat_json.h"

using namespace baxter_pivoting;

// ---- flat JSON ---------------------------------------------------------------------------------
TEST(FlatJson, ParsesBaxterGripperArgs) {
  std::map<std::string, double> v;
  std::string err;
  ASSERT_TRUE(parseFlatJsonNumbers("{\"position\": 42.5}", &v, &err)) << err;
  EXPECT_DOUBLE_EQ(v.at("position"), 42.5);
  ASSERT_TRUE(parseFlatJsonNumbers(" {\"velocity\":50.0, \"moving_force\": 40, \"dead_zone\": 5e0 } ", &v, &err));
  EXPECT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v.at("dead_zone"), 5.0);
  ASSERT_TRUE(parseFlatJsonNumbers("", &v, &err));
  EXPECT_TRUE(v.empty());
  ASSERT_TRUE(parseFlatJsonNumbers("{}", &v, &err));
}

TEST(FlatJson, RejectsAnythingElse) {
  std::map<std::string, double> v;
  std::string err;
  for (const char* bad : {"position: 3", "{\"position\": \"3\"}", "{\"position\": nan}", "{\"position\": 1e999}",
                          "{\"position\": 3", "{\"position\": 3} x", "{\"a\": {\"b\": 1}}", "[1, 2]",
                          "{\"position\": true}", "{position: 3}"}) {
    err.clear();
    EXPECT_FALSE(parseFlatJsonNumbers(bad, &v, &err)) << bad;
    EXPECT_FALSE(err.empty()) << bad;
  }
}
