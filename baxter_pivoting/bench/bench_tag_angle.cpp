// Tag angle accuracy and speed on rendered still frames (the core TagRenderer, the same geometry
// as the rostests: a 3 cm tag36h11 6 cm along the tool, a 960x540 camera 0.35 m above the pivot).
// Targets: mean |error| < 0.005 rad, max < 0.02 rad over 0..1.75 rad; >= 30 frames/s for
// detection + pose + angle on one core.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "baxter_pivoting/tag/tag_detector.h"
#include "baxter_pivoting/tag/tag_geometry.h"
#include "baxter_pivoting/tag/tag_renderer.h"
#include "baxter_pivoting/testing/tag_scene.h"

using namespace baxter_pivoting;
using baxter_pivoting::testing::pivotTcamera;
using baxter_pivoting::testing::pivotTtag;

namespace {

PinholeCamera camera() { return baxter_pivoting::testing::kinectLikeCamera(); }
CameraIntrinsics intrinsics() { return baxter_pivoting::testing::intrinsicsOf(camera()); }

struct Frame {
  double theta;
  cv::Mat image;
};

std::vector<Frame> renderSweep(double noise_sigma, unsigned seed, double distance = 0.35, int step = 1) {
  TagAppearance appearance;
  const TagRenderer renderer(appearance);
  cv::RNG rng(seed);
  std::vector<Frame> frames;
  for (int i = 0; i <= 175; i += step) {
    const double theta = 0.01 * i;
    cv::Mat image = renderer.render(camera(), pivotTcamera(distance).inverse() * pivotTtag(theta));
    if (noise_sigma > 0.0) {
      cv::Mat n(image.size(), CV_16SC1), noisy;
      rng.fill(n, cv::RNG::NORMAL, 0.0, noise_sigma);
      image.convertTo(noisy, CV_16SC1);
      noisy += n;
      noisy.convertTo(image, CV_8UC1);
    }
    frames.push_back({theta, image});
  }
  return frames;
}

struct Result {
  int found = 0, total = 0;
  double mean_error = 0.0, max_error = 0.0, fps = 0.0;
};

// Detection + pose + angle, one thread: the errors over every frame, and the time per frame.
Result run(const std::vector<Frame>& frames, double decimation, double blur, double distance = 0.35) {
  TagDetectorConfig config;
  config.decimation = decimation;
  config.threads = 1;
  config.blur = blur;
  const TagDetector detector(config);
  const TagGeometryConfig geometry;
  const CameraIntrinsics cam = intrinsics();
  Result r;
  double sum = 0.0;
  const auto measure = [&](const Frame& f) -> std::optional<double> {
    const TagObservation obs = detector.detect(f.image, cam);
    if (!obs.found) return std::nullopt;
    std::vector<Eigen::Isometry3d> poses;
    for (const auto& h : obs.poses) poses.push_back(h.camera_T_tag);
    const ToolAngleEstimate e = toolAngleFromTag(poses, pivotTcamera(distance), geometry);
    if (!e.valid) return std::nullopt;
    return e.angle;
  };
  using Clock = std::chrono::steady_clock;
  auto start = Clock::now();
  for (const Frame& f : frames) {
    ++r.total;
    const std::optional<double> angle = measure(f);
    if (!angle) continue;
    ++r.found;
    const double err = std::abs(wrapAngle(*angle - f.theta));
    sum += err;
    r.max_error = std::max(r.max_error, err);
  }
  r.mean_error = r.found > 0 ? sum / r.found : NAN;
  // The machine is shared: report the best of this pass and two more over 20 frames.
  r.fps = r.total / std::chrono::duration<double>(Clock::now() - start).count();
  for (int pass = 0; pass < 2; ++pass) {
    start = Clock::now();
    for (std::size_t i = 0; i < 20 && i < frames.size(); ++i) measure(frames[i * frames.size() / 20]);
    r.fps = std::max(r.fps, 20.0 / std::chrono::duration<double>(Clock::now() - start).count());
  }
  return r;
}

}  // namespace

int main() {
  const std::vector<double> decimations = {1.0, 1.5, 2.0, 3.0};
  std::printf("## Tag angle: accuracy and speed on rendered still frames\n\n");
  std::printf("176 still frames, tool angle 0 to 1.75 rad in steps of 0.01 rad: a 3 cm tag36h11 6 cm along the tool,\n"
              "seen by a 960x540 pinhole camera (f = 540 px) 0.35 m above the pivot, rendered by the core\n"
              "TagRenderer (4x supersampled); Gaussian pixel noise as given. Detection (libapriltag, one thread),\n"
              "IPPE pose, in-plane angle about the pivot axis; frames/s include all three, one core (best of three passes).\n"
              "Goals: mean |error| < 0.005 rad, max < 0.02 rad, >= 30 frames/s.\n\n");
  std::printf("| noise (grey levels) | decimation | blur (px) | detected | mean abs error (rad) | max abs error (rad) | frames/s |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (double noise : {0.0, 2.0}) {
    const std::vector<Frame> frames = renderSweep(noise, 7);
    // Pixel noise fragments libapriltag's thresholded image into many small segments, which costs
    // time at full resolution; decimation or a little blur (quad_sigma) removes them.
    for (double blur : {0.0, 0.8}) {
      for (double d : decimations) {
        const Result r = run(frames, d, blur);
        std::printf("| %.0f | %.1f | %.1f | %d/%d | %.5f | %.5f | %.1f |\n", noise, d, blur, r.found, r.total, r.mean_error,
                    r.max_error, r.fps);
      }
    }
  }
  std::printf("\n");

  std::printf("## Tag angle: decimation and distance\n\n");
  std::printf("Decimation finds quads on a smaller image, so small (far) tags are lost first; the corners are still\n"
              "refined at full resolution. 18 frames over 0..1.75 rad per cell, noise 2 grey levels, blur 0.8 px;\n"
              "the 3 cm tag's black square is about 540 px * 0.03 m / distance wide.\n\n");
  std::printf("| camera distance (m) | tag (px) | decimation | detected | mean abs error (rad) | max abs error (rad) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (double distance : {0.35, 0.7, 1.0, 1.4}) {
    const std::vector<Frame> frames = renderSweep(2.0, 11, distance, 10);
    for (double d : decimations) {
      const Result r = run(frames, d, 0.8, distance);
      std::printf("| %.2f | %.0f | %.1f | %d/%d | %.5f | %.5f |\n", distance, camera().fx * 0.03 / distance, d, r.found,
                  r.total, r.mean_error, r.max_error);
    }
  }
  std::printf("\n");
  return 0;
}
