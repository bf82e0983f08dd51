#include "baxter_pivoting/tag/tag_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {
using validation::require;
double wrapAngle(double angle) {
  double a = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
  if (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

void TagGeometryConfig::validate() const {
  require(std::isfinite(mounting_offset), "mounting_offset must be finite");
  require(reference_direction.allFinite() && reference_direction.norm() > 1e-9,
          "reference_direction must be a non-zero (x, y) direction in the pivot frame");
  require(std::isfinite(max_tilt) && max_tilt > 0.0 && max_tilt <= M_PI / 2, "max_tilt must be in (0, pi/2]");
  require(std::isfinite(ambiguity_tilt_margin) && ambiguity_tilt_margin >= 0.0, "ambiguity_tilt_margin must be >= 0");
}

double inPlaneAngle(const Eigen::Matrix3d& R, bool tag_z_along_axis) {
  // The rotation about z closest (Frobenius) to R in its first two columns: for tag z = +z the
  // tag axes are x = (c, s, 0), y = (-s, c, 0); for tag z = -z, x = (c, s, 0), y = (s, -c, 0).
  // Maximising x.x_hat + y.y_hat over the angle gives the atan2 forms below.
  const Eigen::Vector3d x = R.col(0), y = R.col(1);
  return tag_z_along_axis ? std::atan2(x.y() - y.x(), x.x() + y.y()) : std::atan2(x.y() + y.x(), x.x() - y.y());
}

Eigen::Vector2d toolDirection(double angle, const TagGeometryConfig& config) {
  const double reference_angle = std::atan2(config.reference_direction.y(), config.reference_direction.x());
  return Eigen::Vector2d(std::cos(reference_angle + angle), std::sin(reference_angle + angle));
}

ToolAngleEstimate toolAngleFromTag(const std::vector<Eigen::Isometry3d>& hypotheses, const Eigen::Isometry3d& pivot_T_camera,
                                   const TagGeometryConfig& config, std::optional<double> last_angle) {
  ToolAngleEstimate best;
  if (hypotheses.empty()) {
    best.reason = "no tag pose";
    return best;
  }
  const double reference_angle = std::atan2(config.reference_direction.y(), config.reference_direction.x());
  std::vector<ToolAngleEstimate> candidates;
  for (std::size_t i = 0; i < hypotheses.size(); ++i) {
    ToolAngleEstimate c;
    c.hypothesis = i;
    c.pivot_T_tag = pivot_T_camera * hypotheses[i];
    const Eigen::Matrix3d R = c.pivot_T_tag.linear();
    const double normal_z = R(2, 2);
    c.tilt = std::acos(std::min(1.0, std::abs(normal_z)));
    c.angle = wrapAngle(inPlaneAngle(R, normal_z >= 0.0) - config.mounting_offset - reference_angle);
    candidates.push_back(c);
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const ToolAngleEstimate& a, const ToolAngleEstimate& b) { return a.tilt < b.tilt; });
  best = candidates.front();
  if (candidates.size() > 1 && candidates[1].tilt - best.tilt < config.ambiguity_tilt_margin) {
    best.ambiguous = true;
    if (last_angle) {
      const auto distance = [&](const ToolAngleEstimate& c) { return std::abs(wrapAngle(c.angle - *last_angle)); };
      if (distance(candidates[1]) < distance(best)) {
        best = candidates[1];
        best.ambiguous = true;
      }
    }
  }
  if (best.tilt > config.max_tilt) {
    best.reason = "tag plane tilted " + formatNumber(best.tilt) + " rad from the pivot axis (max " +
                  formatNumber(config.max_tilt) + "): not the tool's tag, or a wrong camera transform";
    return best;
  }
  const Eigen::Vector2d along = toolDirection(best.angle, config);
  best.tag_distance = along.dot(best.pivot_T_tag.translation().head<2>());
  // A depth error dz scales the camera-frame position p by dz / p.z along its ray.
  const Eigen::Vector3d p = hypotheses[best.hypothesis].translation();
  if (p.z() > 0.0) best.depth_sensitivity = along.dot((pivot_T_camera.linear() * p).head<2>()) / p.z();
  best.valid = true;
  return best;
}

void StillnessConfig::validate() const {
  require(std::isfinite(threshold) && threshold > 0.0, "stillness threshold must be positive");
  require(std::isfinite(window) && window > 0.0, "stillness window must be positive");
  require(min_samples >= 2, "stillness min_samples must be >= 2");
  require(std::isfinite(jump_threshold) && jump_threshold > threshold, "jump_threshold must exceed the stillness threshold");
  require(std::isfinite(place_jump) && place_jump > 0.0, "place_jump must be positive");
}

AngleTracker::AngleTracker(const StillnessConfig& config) : config_(config) { config_.validate(); }

void AngleTracker::reset() {
  samples_.clear();
  suspect_.reset();
}

SampleVerdict AngleTracker::add(double stamp, std::optional<double> angle, double distance) {
  if (!angle || !std::isfinite(*angle) || !std::isfinite(stamp)) {
    reset();
    return SampleVerdict::kMissing;
  }
  // Only what was watched continuously counts: a step back in time or a long gap restarts.
  if (!samples_.empty() && (stamp < samples_.back().stamp || stamp - samples_.back().stamp > config_.window)) reset();
  if (std::isfinite(distance)) {
    const std::optional<DistanceStats> places = distanceStats();
    if (places && std::abs(distance - places->median) > config_.place_jump) reset();
  }
  if (suspect_) {
    const Sample suspect = *suspect_;
    suspect_.reset();
    if (std::abs(wrapAngle(*angle - suspect.unwrapped)) <= config_.jump_threshold && stamp >= suspect.stamp) {
      // Two samples agree on the new angle: the tool really moved.
      samples_.clear();
      push(suspect.stamp, suspect.unwrapped, suspect.distance);
      push(stamp, *angle, distance);
      return SampleVerdict::kAccepted;
    }
    // Otherwise the suspect was an outlier; judge this sample on its own.
  }
  if (stationary()) {
    const double still = *median();
    if (std::abs(wrapAngle(*angle - still)) > config_.jump_threshold) {
      suspect_ = Sample{stamp, *angle, distance};
      return SampleVerdict::kImplausibleJump;
    }
  }
  push(stamp, *angle, distance);
  return SampleVerdict::kAccepted;
}

void AngleTracker::push(double stamp, double angle, double distance) {
  const double unwrapped = samples_.empty() ? wrapAngle(angle)
                                            : samples_.back().unwrapped + wrapAngle(angle - samples_.back().unwrapped);
  samples_.push_back(Sample{stamp, unwrapped, distance});
  trim();
}

void AngleTracker::trim() {
  // Keep exactly one sample at or before the window's start, so a full window spans >= window s,
  // and never fewer than min_samples: a camera slower than min_samples per window (a short window,
  // or a hand camera at a low frame rate) would otherwise never hold enough to call the tool still.
  const double start = samples_.back().stamp - config_.window;
  while (samples_.size() > config_.min_samples && samples_[1].stamp <= start) samples_.pop_front();
}

bool AngleTracker::stationary() const {
  if (samples_.size() < config_.min_samples) return false;
  if (samples_.back().stamp - samples_.front().stamp < config_.window - 1e-9) return false;
  return spread() <= config_.threshold;
}

double AngleTracker::spread() const {
  if (samples_.size() < 2) return 0.0;
  const auto [lo, hi] = std::minmax_element(samples_.begin(), samples_.end(),
                                            [](const Sample& a, const Sample& b) { return a.unwrapped < b.unwrapped; });
  return hi->unwrapped - lo->unwrapped;
}

std::optional<double> AngleTracker::median() const {
  if (samples_.empty()) return std::nullopt;
  std::vector<double> values;
  for (const Sample& s : samples_) values.push_back(s.unwrapped);
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double m = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return wrapAngle(m);
}

std::optional<AngleTracker::DistanceStats> AngleTracker::distanceStats() const {
  std::vector<double> values;
  for (const Sample& s : samples_)
    if (std::isfinite(s.distance)) values.push_back(s.distance);
  if (values.empty()) return std::nullopt;
  DistanceStats out;
  out.count = values.size();
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  out.stddev = values.size() > 1 ? std::sqrt(ss / static_cast<double>(values.size() - 1)) : 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  out.median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return out;
}

std::optional<double> AngleTracker::lastAngle() const {
  if (samples_.empty()) return std::nullopt;
  return wrapAngle(samples_.back().unwrapped);
}

}  // namespace baxter_pivoting
