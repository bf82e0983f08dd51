// The MuJoCo world's calibration bench (issue 29 item 5, the part that runs without ROS): stage 2
// run in the world directly -- the fingers opened to d, the tool handed theta_dot_0 about the
// pivot axis (an instantaneous stop) -- over a grid of (theta_dot_0, d) in both directions, then
// Eq. 4's release (J theta_dd = -mu theta_dot - xi (d0 - d) sgn theta_dot, from rest at the stop)
// fitted to the landings: the fitted mu, xi are the world's effective friction. Also: the held
// tool's creep, the pivot point's drift along the tool, where the tool is lost, and the world's
// real-time factor at the node's 1 kHz. Prints Markdown (make bench, bench/RESULTS.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "baxter_pivoting/sim/mujoco_world.h"
#include "baxter_pivoting/testing/baxter_arm.h"

using namespace baxter_pivoting;

namespace {

constexpr double kClosed = 0.016, kMetresPerPercent = 0.0004167;

Eigen::VectorXd startPose(const std::string& side) {
  Eigen::VectorXd q(7);
  const double s = side == "left" ? 1.0 : -1.0;
  q << 0.8955 * s, 0.6469, -0.9990 * s, 2.1906, 0.8369 * s, -0.7067, -0.0022 * s;
  return q;
}

// config/fig8_tilted_pose.yaml's left pose: the approach axis 0.1742 rad below horizontal, g_p -1.7 m/s^2.
Eigen::VectorXd tiltedPose() {
  Eigen::VectorXd q(7);
  q << 1.2883, 0.7042, -1.2392, 1.7815, 0.8975, 0.9041, 0.0;
  return q;
}

std::unique_ptr<MujocoWorld> makeWorld(bool tilted = false, const MujocoWorldConfig& config = {}) {
  const std::string& urdf = baxter_pivoting::testing::baxterUrdf();
  std::vector<SimLimb> limbs;
  for (const std::string side : {"left", "right"}) {
    SimLimb l;
    l.side = side;
    l.kinematics = std::make_unique<ArmKinematics>(ArmKinematics::fromUrdf(urdf, "base", side + "_gripper"));
    l.dynamics = std::make_unique<ArmDynamics>(ArmDynamics::fromUrdf(urdf, "base", side + "_gripper"));
    SimArmConfig a;
    a.names = l.kinematics->jointNames();
    a.limits = l.kinematics->limits();
    a.max_acceleration = {20.0, 60.0, 30.0, 50.0, 450.0, 245.0, 450.0};
    l.arm = std::make_unique<SimArm>(a, tilted && side == "left" ? tiltedPose() : startPose(side));
    SimGripperConfig g;
    g.finger_sigma = 0.0;
    g.start_calibrated = true;
    l.gripper = std::make_unique<SimGripper>(g);
    limbs.push_back(std::move(l));
  }
  return std::make_unique<MujocoWorld>(config, std::move(limbs), 0, urdf, "base",
                                       baxter_pivoting::testing::baxterTipToPivot(), ToolParameters{}, 0.0, true);
}

struct Run {
  double omega0, d, turned, drift;
  bool lost;
  double pads = 0.0, grip = 0.0;  ///< at the end: the pads' separation (m), their normal force (N)
};

void run(MujocoWorld& w, double& t, double seconds) {
  for (const double end = t + seconds - 1e-9; t < end; t += 1e-3) w.step(1e-3, t);
}

Run release(double omega0, double d, bool tilted = false, double theta_start = 0.0,
            const MujocoWorldConfig& config = {}) {
  auto w = makeWorld(tilted, config);
  w->setToolAngle(theta_start);
  double t = 0.0;
  run(*w, t, 0.2);
  w->limb(0).gripper->handle(65538, "go", "{\"position\": " + std::to_string((d - kClosed) / kMetresPerPercent) + "}", t);
  run(*w, t, 0.2);
  const double theta0 = w->snapshotTool().theta;
  const Eigen::Vector3d offset0 = w->toolOffset();
  w->kickTool(omega0);
  int still = 0;
  for (int i = 0; i < 3000 && still < 50; ++i) {
    run(*w, t, 1e-3);
    still = std::abs(w->snapshotTool().omega) < 1e-3 ? still + 1 : 0;
  }
  const Eigen::Vector3d drift = w->toolOffset() - offset0;
  return {omega0, d, w->snapshotTool().theta - theta0, drift.head<2>().norm(),
          w->toolOffset().norm() > 0.005 || !w->gripping(0), w->fingerDistance(), w->gripForce()};
}

// Eq. 4 from rest at the stop: the landing of a tool at theta_dot_0 under viscous mu and Coulomb
// xi (d0 - d), closed form (zero mu: the Coulomb limit).
double eq4(double mu, double xi, double omega0, double d) {
  const ToolParameters tool;
  const double j = tool.pivotInertia();
  const double b = xi * (tool.d0 - d) / j, w = std::abs(omega0);
  if (b <= 0.0) return NAN;
  const double a = mu / j;
  const double theta = a < 1e-9 ? w * w / (2.0 * b) : w / a - b / (a * a) * std::log1p(a * w / b);
  return std::copysign(theta, omega0);
}

// Eq. 4 with in-plane gravity (g in the pivot frame), integrated: J theta_dd = -mu theta_dot -
// xi (d0 - d) sgn(theta_dot) + m r (cos theta g_y - sin theta g_x), until it stops (then it stays
// if gravity is within the holding torque).
double eq4Gravity(double mu, double xi, double omega0, double d, double theta0, const Eigen::Vector3d& g) {
  const ToolParameters tool;
  const double j = tool.pivotInertia(), h = 1e-5, coulomb = xi * (tool.d0 - d);
  double th = theta0, w = omega0;
  for (int i = 0; i < 500000; ++i) {
    const double grav = tool.mass * tool.radius * (std::cos(th) * g.y() - std::sin(th) * g.x());
    const double next = w + h * (-mu * w - coulomb * (w > 0 ? 1.0 : -1.0) + grav) / j;
    if (next * w <= 0.0) {
      if (std::abs(grav) <= coulomb) break;  // held where it stopped
    }
    w = next;
    th += h * w;
  }
  return th - theta0;
}

double rms(const std::vector<Run>& runs, double mu, double xi, double* worst = nullptr) {
  double s = 0.0, m = 0.0;
  for (const Run& r : runs) {
    const double e = eq4(mu, xi, r.omega0, r.d) - r.turned;
    s += e * e;
    m = std::max(m, std::abs(e));
  }
  if (worst) *worst = m;
  return std::sqrt(s / runs.size());
}

}  // namespace

int main() {
  std::printf("## MuJoCo world: calibration of the release (stage 2 in the world directly)\n\n");
  std::printf("Default world/mujoco settings (config/sim.yaml), the paper's tool; each run: fingers closed 0.2 s, "
              "opened to d 0.2 s, the tool handed theta_dot_0 about the pivot axis; landing when |omega| < 1e-3 "
              "rad/s for 50 ms.\n\n");
  std::vector<Run> runs, fit_runs;
  std::printf("| theta_dot_0 (rad/s) | d (mm) | turned (rad) | pivot drift along the tool (mm) | lost |\n|---|---|---|---|---|\n");
  for (const double d : {0.0171, 0.0175, 0.0179, 0.0183, 0.0187}) {
    for (const double w : {5.0, 9.0, 13.0, -9.0}) {
      const Run r = release(w, d);
      runs.push_back(r);
      std::printf("| %.0f | %.1f | %.4f | %.2f | %s |\n", w, d * 1e3, r.turned, r.drift * 1e3, r.lost ? "yes" : "no");
      if (!r.lost && std::abs(r.turned) <= 1.5) fit_runs.push_back(r);
    }
  }
  // Least squares over (mu, xi): a log grid, then a finer one around the best.
  double best_mu = 0.0, best_xi = 1.0, best = INFINITY;
  auto search = [&](double mu_lo, double mu_hi, double xi_lo, double xi_hi) {
    for (int i = 0; i <= 60; ++i)
      for (int k = 0; k <= 60; ++k) {
        const double mu = i == 0 && mu_lo <= 1e-9 ? 0.0 : mu_lo * std::pow(mu_hi / mu_lo, i / 60.0);
        const double xi = xi_lo * std::pow(xi_hi / xi_lo, k / 60.0);
        const double e = rms(fit_runs, mu, xi);
        if (e < best) best = e, best_mu = mu, best_xi = xi;
      }
  };
  search(1e-7, 1e-2, 0.5, 100.0);
  search(std::max(best_mu / 3.0, 1e-8), std::max(best_mu * 3.0, 1e-6), best_xi / 1.5, best_xi * 1.5);
  double worst = 0.0;
  const double r = rms(fit_runs, best_mu, best_xi, &worst);
  double paper_worst = 0.0;
  const double paper = rms(fit_runs, 0.00568, 11.976, &paper_worst);
  std::printf("\nEq. 4 fitted on the %zu runs that turned <= 1.5 rad and kept the tool: **mu_eff %.3g N m s/rad, "
              "xi_eff %.3g N**; residuals %.1f mrad rms, %.1f max. The paper's friction (mu 0.00568, xi 11.976) on "
              "the same runs: %.0f mrad rms, %.0f max.\n\n",
              fit_runs.size(), best_mu, best_xi, r * 1e3, worst * 1e3, paper * 1e3, paper_worst * 1e3);

  // The tilted plane: in-plane gravity along the tool at 0, across it at +-pi/2.
  {
    auto probe = makeWorld(true);
    const Eigen::Vector3d g = probe->basePivot().linear().transpose() * Eigen::Vector3d(0, 0, -9.81);
    std::printf("Tilted plane (config/fig8_tilted_pose.yaml, in-plane gravity (%.2f, %.2f) m/s^2 in the pivot "
                "frame), from the tool at pi/2 (gravity across it), against Eq. 4 + gravity with the fitted mu_eff, "
                "xi_eff:\n\n| theta_dot_0 (rad/s) | d (mm) | turned (rad) | Eq. 4 + gravity (rad) | lost |\n|---|---|---|---|---|\n",
                g.x(), g.y());
    double s2 = 0.0;
    int n = 0;
    for (const double d : {0.0175, 0.0183})
      for (const double w : {9.0, -9.0}) {
        const Run r = release(w, d, true, M_PI / 2.0);
        const double model = eq4Gravity(best_mu, best_xi, w, d, M_PI / 2.0, g);
        std::printf("| %.0f | %.1f | %.4f | %.4f | %s |\n", w, d * 1e3, r.turned, model, r.lost ? "yes" : "no");
        s2 += (r.turned - model) * (r.turned - model);
        ++n;
      }
    std::printf("\nTilted residual %.1f mrad rms over %d runs.\n\n", 1e3 * std::sqrt(s2 / n), n);
  }
  // Where the tool is lost: the widest openings at the fastest kick.
  {
    MujocoWorldConfig box;
    box.pad_shape = "box";
    box.pad_size = 0.005;
    for (const MujocoWorldConfig& c : {MujocoWorldConfig{}, box}) {
      std::printf("Losing the tool (13 rad/s, %s pads):", c.pad_shape.c_str());
      for (const double d : {0.0188, 0.0189, 0.0192}) {
        const Run r = release(13.0, d, false, 0.0, c);
        std::printf(" d %.2f mm: %s (turned %.2f rad, pads %.2f mm apart, %.1f N);", d * 1e3, r.lost ? "lost" : "kept",
                    r.turned, r.pads * 1e3, r.grip);
      }
      std::printf("\n\n");
    }
  }
  // A held tool: closed fingers, 2 s.
  {
    auto w = makeWorld();
    double t = 0.0;
    run(*w, t, 0.5);
    const double a = w->snapshotTool().theta;
    const Eigen::Vector3d o = w->toolOffset();
    run(*w, t, 2.0);
    std::printf("Held tool (fingers closed, 0 %%, grip force %.1f N): creep %.2e rad/s, drift %.3f mm/s.\n\n",
                w->gripForce(), (w->snapshotTool().theta - a) / 2.0, (w->toolOffset() - o).norm() * 1e3 / 2.0);
  }
  // Real time: the whole world (both arms, 18 bodies moving, the pads and the tool) at 1 kHz steps.
  {
    auto w = makeWorld();
    double t = 0.0;
    const auto start = std::chrono::steady_clock::now();
    run(*w, t, 5.0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("Speed: 5 s of the held world at 1 kHz node steps (%g ms MuJoCo steps) in %.2f s: real-time factor "
                "**%.1f** on one core.\n\n",
                w->config().timestep * 1e3, wall, 5.0 / wall);
  }
  return 0;
}
