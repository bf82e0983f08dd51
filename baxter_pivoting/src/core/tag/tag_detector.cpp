#include "baxter_pivoting/tag/tag_detector.h"

#include <apriltag/apriltag.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "baxter_pivoting/tag/tag_family.h"

namespace baxter_pivoting {
using validation::require;

void CameraIntrinsics::validate() const {
  require(width > 0 && height > 0, "camera size must be positive, got " + formatNumber(width) + "x" +
                                       formatNumber(height));
  require(validation::isPositiveFinite(fx) && validation::isPositiveFinite(fy), "camera focal lengths must be positive");
  require(std::isfinite(cx) && std::isfinite(cy), "camera principal point must be finite");
  for (double d : distortion) require(std::isfinite(d), "camera distortion coefficients must be finite");
  const size_t n = distortion.size();
  require(n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14,
          "camera distortion must have 0, 4, 5, 8, 12 or 14 coefficients, got " + formatNumber(n));
}

void TagDetectorConfig::validate() const {
  require(validation::isPositiveFinite(edge_size), "tag edge_size must be a positive length in m");
  require(std::isfinite(decimation) && decimation >= 1.0, "detector decimation must be >= 1");
  require(threads >= 1, "detector threads must be >= 1");
  require(std::isfinite(sharpening) && sharpening >= 0.0, "detector sharpening must be >= 0");
  require(std::isfinite(blur) && blur >= 0.0, "detector blur must be >= 0");
  require(max_hamming >= 0 && max_hamming <= 2, "detector max_hamming must be in 0..2");
  require(std::isfinite(min_decision_margin) && min_decision_margin >= 0.0, "detector min_decision_margin must be >= 0");
  require(std::isfinite(edge_margin) && edge_margin >= 0.0, "detector edge_margin must be >= 0");
  require(validation::isPositiveFinite(max_reprojection_error), "detector max_reprojection_error must be positive");
}

std::array<Eigen::Vector3d, 4> tagCornerPoints(double edge_size) {
  const double h = edge_size / 2.0;
  return {Eigen::Vector3d(-h, h, 0.0), Eigen::Vector3d(h, h, 0.0), Eigen::Vector3d(h, -h, 0.0),
          Eigen::Vector3d(-h, -h, 0.0)};
}

struct TagDetector::Impl {
  TagFamilyPtr family;
  apriltag_detector_t* detector = nullptr;
  double outer_scale = 1.0;  // whole tag (white border included) / black square, edge ratio
  ~Impl() {
    if (detector != nullptr) apriltag_detector_destroy(detector);
  }
};

TagDetector::TagDetector(const TagDetectorConfig& config) : config_(config), impl_(new Impl) {
  config_.validate();
  impl_->family = createTagFamily(config_.family);
  if (config_.id < 0 || static_cast<uint32_t>(config_.id) >= impl_->family->ncodes)
    throw std::invalid_argument("tag id " + formatNumber(config_.id) + " is outside family " + config_.family +
                                " (ids 0.." + formatNumber(impl_->family->ncodes - 1) + ")");
  impl_->outer_scale = static_cast<double>(impl_->family->total_width) / impl_->family->width_at_border;
  impl_->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl_->detector, impl_->family.get(), config_.max_hamming);
  impl_->detector->quad_decimate = static_cast<float>(config_.decimation);
  impl_->detector->quad_sigma = static_cast<float>(config_.blur);
  impl_->detector->nthreads = config_.threads;
  impl_->detector->decode_sharpening = config_.sharpening;
  impl_->detector->refine_edges = true;  // kAprilTagPixelOffset was measured with it on
}

TagDetector::~TagDetector() = default;

namespace {

void checkImage(const cv::Mat& mono8, const CameraIntrinsics& camera) {
  camera.validate();
  if (mono8.type() != CV_8UC1) throw std::invalid_argument("TagDetector::detect needs a mono8 image");
  if (mono8.cols != camera.width || mono8.rows != camera.height)
    throw std::invalid_argument("image size " + formatNumber(mono8.cols) + "x" + formatNumber(mono8.rows) +
                                " differs from the camera's " + formatNumber(camera.width) + "x" +
                                formatNumber(camera.height));
}

struct TagCount {
  int matches = 0;    ///< detections of the configured id
  int other_ids = 0;  ///< detections of any other id
};

/// Runs the detector; the first detection of `id` gives `obs` its corners and decision margin.
TagCount findTag(apriltag_detector_t* detector, const cv::Mat& mono8, int id, TagObservation* obs) {
  image_u8_t im{mono8.cols, mono8.rows, static_cast<int32_t>(mono8.step), mono8.data};
  zarray_t* detections = apriltag_detector_detect(detector, &im);
  TagCount count;
  for (int i = 0; i < zarray_size(detections); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(detections, i, &det);
    if (det->id != id) {
      ++count.other_ids;
      continue;
    }
    if (++count.matches > 1) continue;
    obs->decision_margin = det->decision_margin;
    for (int k = 0; k < 4; ++k)
      obs->corners[k] = Eigen::Vector2d(det->p[k][0], det->p[k][1]) - Eigen::Vector2d::Constant(kAprilTagPixelOffset);
  }
  apriltag_detections_destroy(detections);
  return count;
}

/// Why the detections do not give one well-decoded tag ("" when they do).
std::string detectionProblem(const TagCount& count, const TagObservation& obs, const TagDetectorConfig& config) {
  if (count.matches == 0)
    return "tag " + formatNumber(config.id) + " not seen" +
           (count.other_ids > 0 ? " (" + formatNumber(count.other_ids) + " other tag(s) ignored)" : "");
  if (count.matches > 1) return "tag " + formatNumber(config.id) + " seen " + formatNumber(count.matches) + " times";
  if (obs.decision_margin < config.min_decision_margin)
    return "tag decoded with a low decision margin " + formatNumber(obs.decision_margin) + " (partly covered or blurred?)";
  return "";
}

/// Whole tag in view: the outer edge of the white border (the black square's corners scaled
/// about the centre through the tag's homography) must keep edge_margin px inside the image.
/// Corner accuracy depends on that border, and a cut tag must not give an angle.
bool cutByImageEdge(const std::array<Eigen::Vector2d, 4>& corners, double outer_scale, const CameraIntrinsics& camera,
                    double edge_margin) {
  std::vector<cv::Point2f> ideal = {{-1.f, 1.f}, {1.f, 1.f}, {1.f, -1.f}, {-1.f, -1.f}};
  std::vector<cv::Point2f> image_corners;
  for (const Eigen::Vector2d& c : corners) image_corners.emplace_back(static_cast<float>(c.x()), static_cast<float>(c.y()));
  const cv::Mat H = cv::getPerspectiveTransform(ideal, image_corners);
  std::vector<cv::Point2f> outer_ideal, outer;
  for (const cv::Point2f& p : ideal) outer_ideal.emplace_back(p * static_cast<float>(outer_scale));
  cv::perspectiveTransform(outer_ideal, outer, H);
  const double lo = -0.5 + edge_margin;
  for (const cv::Point2f& p : outer) {
    if (p.x < lo || p.y < lo || p.x > camera.width - 0.5 - edge_margin || p.y > camera.height - 0.5 - edge_margin)
      return true;
  }
  return false;
}

/// Both planar pose hypotheses (IPPE), undistorting through the camera's own model: those in front
/// of the camera, the best fit first.
std::vector<TagPoseHypothesis> poseHypotheses(const std::array<Eigen::Vector2d, 4>& corners, double edge_size,
                                              const CameraIntrinsics& camera) {
  std::vector<cv::Point3d> object;
  for (const Eigen::Vector3d& p : tagCornerPoints(edge_size)) object.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> pixels;
  for (const Eigen::Vector2d& c : corners) pixels.emplace_back(c.x(), c.y());
  const cv::Matx33d K(camera.fx, 0.0, camera.cx, 0.0, camera.fy, camera.cy, 0.0, 0.0, 1.0);
  cv::Mat distortion = camera.distortion.empty() ? cv::Mat() : cv::Mat(camera.distortion, true).reshape(1, 1);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat errors;
  const int solutions =
      cv::solvePnPGeneric(object, pixels, K, distortion, rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE,
                          cv::noArray(), cv::noArray(), errors);
  std::vector<TagPoseHypothesis> poses;
  for (int s = 0; s < solutions; ++s) {
    cv::Mat R;
    cv::Rodrigues(rvecs[s], R);
    TagPoseHypothesis hyp;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) hyp.camera_T_tag.linear()(r, c) = R.at<double>(r, c);
      hyp.camera_T_tag.translation()(r) = tvecs[s].at<double>(r);
    }
    hyp.reprojection_error = errors.at<double>(s);
    if (hyp.camera_T_tag.translation().z() > 0.0) poses.push_back(hyp);
  }
  std::sort(poses.begin(), poses.end(),
            [](const TagPoseHypothesis& a, const TagPoseHypothesis& b) { return a.reprojection_error < b.reprojection_error; });
  return poses;
}

}  // namespace

TagObservation TagDetector::detect(const cv::Mat& mono8, const CameraIntrinsics& camera) const {
  checkImage(mono8, camera);
  TagObservation obs;
  const TagCount count = findTag(impl_->detector, mono8, config_.id, &obs);
  obs.reason = detectionProblem(count, obs, config_);
  if (!obs.reason.empty()) return obs;
  if (cutByImageEdge(obs.corners, impl_->outer_scale, camera, config_.edge_margin)) {
    obs.reason = "tag cut by the image edge";
    return obs;
  }
  obs.poses = poseHypotheses(obs.corners, config_.edge_size, camera);
  if (obs.poses.empty()) {
    obs.reason = "no pose in front of the camera";
    return obs;
  }
  if (!(obs.poses.front().reprojection_error <= config_.max_reprojection_error)) {
    obs.reason = "tag corners do not fit a square (reprojection error " +
                 formatNumber(obs.poses.front().reprojection_error) + " px)";
    obs.poses.clear();
    return obs;
  }
  obs.found = true;
  obs.id = config_.id;
  return obs;
}

}  // namespace baxter_pivoting
