// The grasp as the simulated world makes it measurable: /pivot/sim/regrasp moves the grip along the
// tool (r becomes r + shift) and the tag with the tool, so tag_angle's tag_pose sees the tag's
// distance from the pivot change by the shift; and the gripper state's force is zero until the
// fingers reach the tool's thickness d0 and then k (d0 - d) / full scale, the true separation's.
#include <geometry_msgs/PoseStamped.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdio>
#include <sstream>

#include "baxter_pivoting/Regrasp.h"
#include "baxter_pivoting/SetToolAngle.h"
#include "sim_test_fixture.h"

using namespace baxter_pivoting;
using baxter_pivoting::test::SimBaxterFixture;

class SimGraspTest : public SimBaxterFixture {
 protected:
  void SetUp() override {
    SimBaxterFixture::SetUp();
    pose_sub_ = nh_.subscribe("/pivot/tag_pose", 50, &SimGraspTest::onPose, this);
  }
  void onPose(const geometry_msgs::PoseStamped& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    poses_.push_back(m);
  }
  double param(const std::string& name) {
    double v = NAN;
    EXPECT_TRUE(nh_.getParam(name, v)) << name;
    return v;
  }
  /// The tag's mean distance from the pivot point in the pivot plane over `n` frames taken after now.
  double tagDistance(const Eigen::Isometry3d& pivot_T_camera, std::size_t n = 10) {
    std::size_t first = 0;
    const ros::Time after = ros::Time::now() + ros::Duration(0.1);  // past frames rendered before
    {
      std::lock_guard<std::mutex> lock(mutex_);
      first = poses_.size();
    }
    std::vector<double> d;
    waitFor([&] {
      d.clear();
      for (std::size_t i = first; i < poses_.size(); ++i) {
        if (poses_[i].header.stamp <= after) continue;
        Eigen::Isometry3d camera_T_tag;
        tf2::fromMsg(poses_[i].pose, camera_T_tag);
        const Eigen::Vector3d p = pivot_T_camera * camera_T_tag.translation();
        d.push_back(std::hypot(p.x(), p.y()));
      }
      return d.size() >= n;
    }, 10.0);
    EXPECT_GE(d.size(), n) << "tag_angle published too few tag poses";
    double sum = 0.0;
    for (double x : d) sum += x;
    return d.empty() ? NAN : sum / d.size();
  }
  std::vector<geometry_msgs::PoseStamped> poses_;
  ros::Subscriber pose_sub_;  // last: destroyed first, while poses_ still exists
};

TEST_F(SimGraspTest, RegraspMovesTheGripAndTheTagWithTheTool) {
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  Eigen::Isometry3d pivot_T_camera;
  try {
    pivot_T_camera = tf2::transformToEigen(
        buffer.lookupTransform("pivot", "pivot_camera", ros::Time(0), ros::Duration(10.0)).transform);
  } catch (const tf2::TransformException& e) {
    FAIL() << "no transform pivot <- pivot_camera within 10 s: " << e.what();
  }
  ros::ServiceClient set_angle = nh_.serviceClient<SetToolAngle>("/pivot/sim/set_tool_angle");
  ros::ServiceClient regrasp = nh_.serviceClient<Regrasp>("/pivot/sim/regrasp");
  ASSERT_TRUE(set_angle.waitForExistence(ros::Duration(5.0)));
  ASSERT_TRUE(regrasp.waitForExistence(ros::Duration(5.0)));
  SetToolAngle angle;
  angle.request.angle = 0.3;
  ASSERT_TRUE(set_angle.call(angle) && angle.response.success);

  // r now: a refused call answers it (the MuJoCo world's tool creeps a little along itself, so
  // r is its own, not exactly world/tool/radius; 0.5 mm allows for that creep between calls).
  Regrasp srv;
  srv.request.shift = std::nan("");
  ASSERT_TRUE(regrasp.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("finite"), std::string::npos) << srv.response.message;
  const double r = srv.response.radius;
  EXPECT_NEAR(r, param("/pivot/sim_baxter/world/tool/radius"), 5e-4);
  const double tag_offset = param("/pivot/sim_baxter/world/tool/tag_offset");
  const double before = tagDistance(pivot_T_camera);
  EXPECT_NEAR(before, r + tag_offset, 1e-3) << "the tag sits tag_offset from the centre of mass";

  srv.request.shift = 0.012;
  ASSERT_TRUE(regrasp.call(srv));
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_NEAR(srv.response.radius, r + 0.012, 5e-4);
  EXPECT_NEAR(trueAngle(), 0.3, 1e-3) << "the tool keeps its angle";
  const double after = tagDistance(pivot_T_camera);
  std::printf("r %.5f -> %.5f m; tag from the pivot %.5f -> %.5f m\n", r, srv.response.radius, before, after);
  EXPECT_NEAR(after - before, 0.012, 1e-3) << "the tag moved with the tool: " << before << " -> " << after;

  // Refused: nothing changes.
  srv.request.shift = -0.2;
  ASSERT_TRUE(regrasp.call(srv));
  EXPECT_FALSE(srv.response.success);
  EXPECT_NE(srv.response.message.find("r > 0"), std::string::npos) << srv.response.message;
  EXPECT_NEAR(srv.response.radius, r + 0.012, 5e-4);
  EXPECT_NEAR(tagDistance(pivot_T_camera, 5), after, 1e-3);

  srv.request.shift = -0.012;
  ASSERT_TRUE(regrasp.call(srv) && srv.response.success);
  EXPECT_NEAR(srv.response.radius, r, 5e-4);
}

TEST_F(SimGraspTest, ForceRisesWhereTheFingersReachTheTool) {
  sendGripper("calibrate", "");
  ASSERT_TRUE(waitFor([&] { return gripper_.calibrated == EndEffectorState::STATE_TRUE && gripper_.ready == 1; }, 5.0));
  const double k = param("/pivot/sim_baxter/world/gripper/pad_stiffness");
  const double full = param("/pivot/sim_baxter/world/gripper/full_scale_force");
  const double d0 = param("/pivot/sim_baxter/world/tool/d0");
  const double closed = param("/pivot/sim_baxter/world/gripper/closed_distance");
  const double offset = param("/pivot/sim_baxter/world/gripper/finger_offset");
  const double mpp = param("/pivot/gripper/metres_per_percent");
  const double at_d0 = (d0 - closed - offset) / mpp;  // % where the fingers touch the tool
  int above = 0, below = 0;
  for (double p : {30.0, 10.0, at_d0 + 0.5, at_d0 - 0.5, 5.0, 2.0, 0.0}) {
    std::ostringstream args;
    args << "{\"position\": " << p << "}";
    sendGripper("go", args.str());
    ASSERT_TRUE(waitFor([&] { return gripper_.moving == EndEffectorState::STATE_FALSE &&
                                     std::abs(gripper_.position - p) < 1e-3; }, 5.0)) << p;
    sleep(0.05);
    const EndEffectorState st = gripper();
    const double d = closed + st.position * mpp + offset;  // no per-go error: noise is off
    const double expected = 100.0 * std::min(1.0, k * std::max(0.0, d0 - d) / full);
    EXPECT_NEAR(st.force, expected, 0.05) << "at " << p << " %, fingers " << d;
    std::printf("%.2f %%: fingers %.5f m, force %.3f %% (expected %.3f)\n", p, d, st.force, expected);
    if (d > d0) {
      EXPECT_FLOAT_EQ(st.force, 0.0f) << p;
      ++above;
    } else {
      EXPECT_GT(st.force, 0.5) << p;
      ++below;
    }
  }
  EXPECT_EQ(above, 3);
  EXPECT_EQ(below, 4);
}

// The MuJoCo world (sim_grasp_mujoco.test; last: the tool falls out of the opened fingers): the
// force is the pads' contact force, in the same percentage of full scale.
TEST_F(SimGraspTest, MujocoForceIsThePadsContactForce) {
  sendGripper("calibrate", "");
  ASSERT_TRUE(waitFor([&] { return gripper_.calibrated == EndEffectorState::STATE_TRUE && gripper_.ready == 1; }, 5.0));
  const double d0 = param("/pivot/sim_baxter/world/tool/d0");
  const double closed = param("/pivot/sim_baxter/world/gripper/closed_distance");
  const double mpp = param("/pivot/gripper/metres_per_percent");
  auto forceAt = [&](double p) {
    std::ostringstream args;
    args << "{\"position\": " << p << "}";
    sendGripper("go", args.str());
    EXPECT_TRUE(waitFor([&] { return gripper_.moving == EndEffectorState::STATE_FALSE &&
                                     std::abs(gripper_.position - p) < 1e-3; }, 5.0)) << p;
    sleep(0.5);  // the pads settle
    return gripper().force;
  };
  // Closed: each finger's servo at its 35 N clamp, full scale 35 N.
  const double full = forceAt(0.0);
  EXPECT_GT(full, 85.0);
  EXPECT_LE(full, 100.0);
  // 0.4 mm of squeeze: a fifth of that or so (the servo's 33 kN/m over half the squeeze).
  const double light = forceAt((d0 - 0.0004 - closed) / mpp);
  EXPECT_GT(light, 5.0);
  EXPECT_LT(light, 0.5 * full);
  std::printf("force: closed %.2f %%, 0.4 mm squeeze %.2f %%\n", full, light);
  // Far wider than the tool (beyond its 27.5 mm diagonal): nothing between the pads.
  EXPECT_FLOAT_EQ(forceAt((0.040 - closed) / mpp), 0.0f);
}

int main(int argc, char** argv) { return baxter_pivoting::test::runTests(argc, argv, "test_sim_baxter_grasp"); }
