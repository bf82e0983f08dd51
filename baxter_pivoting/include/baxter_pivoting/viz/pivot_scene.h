// What rviz shows of a pivot, as plain geometry in the pivot frame (z the pivot axis, the tool along
// x at theta = 0, design.md): the tool's body at an angle, the goal region as a sector about the
// pivot axis, a landing as a ray, and the friction estimate with its uncertainty as one line of
// text. ROS-free; the pivot_markers node turns these into visualization_msgs markers.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace baxter_pivoting {

/// How the tool is drawn: a flat bar from `behind` m behind the pivot to `length` m ahead of it.
struct ToolDrawing {
  double length = 0.168;  ///< m; by default 2 r of the paper's tool (the centre of mass mid-bar)
  double behind = 0.02;   ///< m
  double width = 0.01;    ///< m, across the tool in the plane of rotation
};

/// The bar's four corners at angle theta (rad), counter-clockwise, z = 0. Throws
/// std::invalid_argument on a non-finite angle or a drawing with non-positive sizes.
std::vector<Eigen::Vector3d> toolOutline(double theta, const ToolDrawing& drawing);

/// The sector [from, to] (rad) of `radius` m about the pivot axis as a triangle list (three points
/// per triangle, the first the pivot), at most `max_step` rad per triangle. Throws
/// std::invalid_argument on from > to, non-finite bounds, a radius or step that is not > 0.
std::vector<Eigen::Vector3d> sectorTriangles(double from, double to, double radius, double max_step = 0.02);

/// The point at `radius` along the ray at angle theta (a landing, drawn from the pivot).
Eigen::Vector3d rayEnd(double theta, double radius);

/// One line: "mu 0.00568 +- 0.0004 N m s/rad, xi 12.0 +- 0.6 N (identified, 5 observations)"; the
/// +- is one standard deviation from the covariance diagonal (omitted where not finite or < 0).
std::string frictionText(double mu, double xi, double var_mu, double var_xi, bool identified,
                         unsigned observations);

}  // namespace baxter_pivoting
