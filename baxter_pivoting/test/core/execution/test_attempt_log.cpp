// Unit tests for the attempt CSV (attempt_log.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "baxter_pivoting/execution/attempt_log.h"

using namespace baxter_pivoting;

TEST(AttemptLog, CsvHasAHeaderOnceAndOneLinePerAttempt) {
  const std::string path = ::testing::TempDir() + "executor_attempts_test.csv";
  std::remove(path.c_str());
  AttemptLog a("goal1");
  AttemptEntry e;
  e.attempt = 1;
  e.target_angle = 0.79;
  e.tolerance = 0.05;
  e.observed_angle = 0.5;
  e.mu = 0.01;
  e.xi = 5.0;
  a.add(e);
  e.attempt = 2;
  e.observed_angle = 0.78;
  e.reached = true;
  a.add(e);
  std::string error;
  ASSERT_TRUE(a.appendCsv(path, &error)) << error;
  AttemptLog b("goal2");
  b.add(e);
  ASSERT_TRUE(b.appendCsv(path, &error)) << error;
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], AttemptLog::csvHeader());
  EXPECT_EQ(lines[1].rfind("goal1,1,0.79,0.05,", 0), 0u);
  EXPECT_EQ(lines[2].substr(lines[2].size() - 2), ",1");
  EXPECT_EQ(lines[3].rfind("goal2,2,", 0), 0u);
  std::remove(path.c_str());
  EXPECT_FALSE(a.appendCsv("/nonexistent_dir/x.csv", &error));
  EXPECT_NE(error.find("/nonexistent_dir"), std::string::npos);
}
