#include "baxter_pivoting/tag/grasp_offset.h"

#include <cmath>
#include <limits>

#include "baxter_pivoting/util/format.h"
#include "baxter_pivoting/util/validation.h"

namespace baxter_pivoting {
using validation::require;

void GraspOffsetConfig::validate() const {
  require(std::isfinite(tag_offset), "tag_offset must be finite");
  require(std::isfinite(tag_offset_sigma) && tag_offset_sigma >= 0.0, "tag_offset_sigma must be >= 0");
  require(std::isfinite(calibration_sigma) && calibration_sigma >= 0.0, "calibration_sigma must be >= 0");
  require(std::isfinite(depth_sigma) && depth_sigma >= 0.0, "depth_sigma must be >= 0");
  require(std::isfinite(min_tag_distance) && min_tag_distance >= 0.0, "min_tag_distance must be >= 0");
}

GraspOffsetReading graspOffsetFromTag(const TagDistanceWindow& w, const GraspOffsetConfig& c) {
  GraspOffsetReading out;
  out.radius = std::numeric_limits<double>::quiet_NaN();
  out.tag_distance = w.median;
  if (w.count == 0 || !std::isfinite(w.median)) {
    out.tag_distance = std::numeric_limits<double>::quiet_NaN();
    out.message = "no tag position over the still window";
    return out;
  }
  if (std::abs(w.median) < c.min_tag_distance) {
    out.message = "the tag's centre lies " + formatNumber(w.median) + " m from the pivot axis, within " +
                  formatNumber(c.min_tag_distance) + " m (min_tag_distance): it overlaps the fingers";
    return out;
  }
  const double r = w.median - c.tag_offset;
  if (!(r > 0.0)) {
    out.message = "the tag at " + formatNumber(w.median) + " m from the pivot and " + formatNumber(c.tag_offset) +
                  " m from the centre of mass (tool/tag_offset) puts the centre of mass at r = " + formatNumber(r) +
                  " m: the tag is not where the configuration says on the tool";
    return out;
  }
  const double scatter = w.count > 1 ? w.stddev / std::sqrt(static_cast<double>(w.count)) : 0.0;
  const double depth = std::abs(w.depth_sensitivity) * c.depth_sigma;
  out.radius = r;
  out.sigma = std::sqrt(scatter * scatter + c.calibration_sigma * c.calibration_sigma + depth * depth +
                        c.tag_offset_sigma * c.tag_offset_sigma);
  out.measured = true;
  out.message = "tag " + formatNumber(w.median) + " m along the tool over " + formatNumber(w.count) +
                " samples: r " + formatNumber(r) + " +- " + formatNumber(out.sigma) + " m (scatter " +
                formatNumber(scatter) + ", calibration " + formatNumber(c.calibration_sigma) + ", depth " +
                formatNumber(depth) + ", placement " + formatNumber(c.tag_offset_sigma) + ")";
  return out;
}

}  // namespace baxter_pivoting
