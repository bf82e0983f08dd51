// The pivot's geometry for rviz (see pivot_scene.h).
#include "baxter_pivoting/viz/pivot_scene.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {
namespace {

Eigen::Vector3d inPlane(double x, double y) { return Eigen::Vector3d(x, y, 0.0); }

std::string withSigma(double value, double variance, int digits) {
  std::ostringstream os;
  os << std::setprecision(digits) << value;
  if (std::isfinite(variance) && variance >= 0.0) os << " +- " << std::setprecision(2) << std::sqrt(variance);
  return os.str();
}

}  // namespace

std::vector<Eigen::Vector3d> toolOutline(double theta, const ToolDrawing& d) {
  if (!std::isfinite(theta)) throw std::invalid_argument("toolOutline: angle must be finite (got " + formatNumber(theta) + ")");
  if (!(d.length > 0.0) || !(d.width > 0.0) || !(d.behind >= 0.0) || !std::isfinite(d.length + d.width + d.behind))
    throw std::invalid_argument("toolOutline: length and width must be > 0, behind >= 0");
  const double c = std::cos(theta), s = std::sin(theta), h = 0.5 * d.width;
  // Along the tool (c, s), across it (-s, c).
  auto at = [&](double along, double across) { return inPlane(c * along - s * across, s * along + c * across); };
  return {at(-d.behind, -h), at(d.length, -h), at(d.length, h), at(-d.behind, h)};
}

std::vector<Eigen::Vector3d> sectorTriangles(double from, double to, double radius, double max_step) {
  if (!std::isfinite(from) || !std::isfinite(to) || from > to)
    throw std::invalid_argument("sectorTriangles: need finite from <= to (got " + formatNumber(from) + ", " +
                                formatNumber(to) + ")");
  if (!(radius > 0.0) || !std::isfinite(radius) || !(max_step > 0.0) || !std::isfinite(max_step))
    throw std::invalid_argument("sectorTriangles: radius and max_step must be > 0");
  const int n = std::max(1, static_cast<int>(std::ceil((to - from) / max_step)));
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(3 * n));
  for (int k = 0; k < n; ++k) {
    const double a = from + (to - from) * k / n, b = from + (to - from) * (k + 1) / n;
    out.push_back(Eigen::Vector3d::Zero());
    out.push_back(rayEnd(a, radius));
    out.push_back(rayEnd(b, radius));
  }
  return out;
}

Eigen::Vector3d rayEnd(double theta, double radius) { return inPlane(radius * std::cos(theta), radius * std::sin(theta)); }

std::string frictionText(double mu, double xi, double var_mu, double var_xi, bool identified,
                         unsigned observations) {
  return "mu " + withSigma(mu, var_mu, 3) + " N m s/rad, xi " + withSigma(xi, var_xi, 3) + " N (" +
         (identified ? "identified" : "not identified") + ", " + formatNumber(observations) + " observation" +
         (observations == 1 ? "" : "s") + ")";
}

}  // namespace baxter_pivoting
