#include "baxter_pivoting/tag/tag_renderer.h"

#include "baxter_pivoting/util/format.h"

#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace baxter_pivoting {
namespace {

// Texture resolution: each tag cell becomes a crisp kTexelsPerCell x kTexelsPerCell block, so the
// cell edges stay sharp under bilinear warping for any tag size up to ~kTexelsPerCell /
// kSupersampling camera pixels per cell, and are within 1/kTexelsPerCell cell beyond that.
constexpr int kTexelsPerCell = 32;
// Each camera pixel of the tag's region is the mean of kSupersampling^2 sub-pixel samples.
constexpr int kSupersampling = 4;
// Nearest depth at which the tag plane is still drawn (a homography is only valid in front).
constexpr double kNearPlane = 1e-3;

}  // namespace

TagRenderer::TagRenderer(const TagAppearance& appearance) : appearance_(appearance) {
  if (!(appearance.edge_size > 0.0) || !std::isfinite(appearance.edge_size))
    throw std::invalid_argument("tag edge_size must be a positive length in m, got " +
                                formatNumber(appearance.edge_size));
  TagFamilyPtr family = createTagFamily(appearance.family);
  if (appearance.id < 0 || static_cast<uint32_t>(appearance.id) >= family->ncodes)
    throw std::invalid_argument("tag id " + formatNumber(appearance.id) + " is outside family " +
                                appearance.family + " (ids 0.." + formatNumber(family->ncodes - 1) + ")");

  std::unique_ptr<image_u8_t, void (*)(image_u8_t*)> cells(apriltag_to_image(family.get(), appearance.id),
                                                           image_u8_destroy);
  const cv::Mat cell_view(cells->height, cells->width, CV_8UC1, cells->buf, static_cast<size_t>(cells->stride));
  cv::resize(cell_view, texture_, cv::Size(), kTexelsPerCell, kTexelsPerCell, cv::INTER_NEAREST);
  // The black square spans width_at_border cells; that is the tag's edge_size.
  texel_size_ = appearance.edge_size / (family->width_at_border * kTexelsPerCell);
}

cv::Mat TagRenderer::render(const PinholeCamera& camera, const Eigen::Isometry3d& camera_T_tag,
                            unsigned char background) const {
  if (camera.width <= 0 || camera.height <= 0 || !(camera.fx > 0.0) || !(camera.fy > 0.0) ||
      !std::isfinite(camera.fx) || !std::isfinite(camera.fy) || !std::isfinite(camera.cx) ||
      !std::isfinite(camera.cy))
    throw std::invalid_argument("TagRenderer::render: the camera needs a positive size and focal lengths");
  cv::Mat image(camera.height, camera.width, CV_8UC1, cv::Scalar(background));

  // Opaque print: visible only from the side its z axis points away from (z goes into the tag).
  const Eigen::Vector3d camera_in_tag = camera_T_tag.inverse().translation();
  if (!(camera_in_tag.z() < 0.0)) return image;

  // Texture pixel (u, v) -> tag plane (x, y): texture pixel centres are at integer coordinates,
  // so the texture's left edge (u = -0.5) is the tag's outer edge.
  const double half_width = 0.5 * texture_.cols * texel_size_;
  Eigen::Matrix3d plane_from_texture;
  plane_from_texture << texel_size_, 0.0, 0.5 * texel_size_ - half_width,  //
      0.0, texel_size_, 0.5 * texel_size_ - half_width,                    //
      0.0, 0.0, 1.0;
  // Tag plane (x, y, 1) -> camera ray: [r1 r2 t].
  const Eigen::Matrix3d& R = camera_T_tag.linear();
  Eigen::Matrix3d ray_from_plane;
  ray_from_plane.col(0) = R.col(0);
  ray_from_plane.col(1) = R.col(1);
  ray_from_plane.col(2) = camera_T_tag.translation();

  // Project the tag's outer corners to find the region to draw.
  const std::array<Eigen::Vector2d, 4> outer = {Eigen::Vector2d(-half_width, -half_width),
                                                Eigen::Vector2d(half_width, -half_width),
                                                Eigen::Vector2d(half_width, half_width),
                                                Eigen::Vector2d(-half_width, half_width)};
  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (const Eigen::Vector2d& corner : outer) {
    const Eigen::Vector3d ray = ray_from_plane * corner.homogeneous();
    if (!(ray.z() > kNearPlane)) return image;
    const double u = camera.fx * ray.x() / ray.z() + camera.cx;
    const double v = camera.fy * ray.y() / ray.z() + camera.cy;
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
  }
  // Pixel i covers [i - 0.5, i + 0.5]; keep one pixel of margin for the blended edge.
  const int x0 = std::max(0, static_cast<int>(std::floor(u_min)) - 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(v_min)) - 1);
  const int x1 = std::min(camera.width - 1, static_cast<int>(std::ceil(u_max)) + 1);
  const int y1 = std::min(camera.height - 1, static_cast<int>(std::ceil(v_max)) + 1);
  if (x1 < x0 || y1 < y0) return image;  // entirely outside the image
  const cv::Rect roi(x0, y0, x1 - x0 + 1, y1 - y0 + 1);

  // Camera ray -> supersampled ROI pixel. Camera pixel x covers sub-pixels S(x - x0) .. S(x - x0) + S - 1,
  // whose centres are at x_s, so x = (x_s + 0.5) / S - 0.5 + x0, i.e. x_s = S (x - x0 + 0.5) - 0.5.
  const double S = kSupersampling;
  Eigen::Matrix3d super_from_pixel;
  super_from_pixel << S, 0.0, S * (0.5 - x0) - 0.5,  //
      0.0, S, S * (0.5 - y0) - 0.5,                  //
      0.0, 0.0, 1.0;
  Eigen::Matrix3d pixel_from_ray;
  pixel_from_ray << camera.fx, 0.0, camera.cx,  //
      0.0, camera.fy, camera.cy,                //
      0.0, 0.0, 1.0;
  const Eigen::Matrix3d H = super_from_pixel * pixel_from_ray * ray_from_plane * plane_from_texture;
  cv::Mat H_cv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) H_cv.at<double>(r, c) = H(r, c);

  // Outside the texture the constant border is the background, so the tag's outer edge is blended
  // with it exactly as the texture's own cell edges are.
  cv::Mat super;
  cv::warpPerspective(texture_, super, H_cv, cv::Size(roi.width * kSupersampling, roi.height * kSupersampling),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(background));
  cv::Mat region = image(roi);
  cv::resize(super, region, roi.size(), 0.0, 0.0, cv::INTER_AREA);
  return image;
}

}  // namespace baxter_pivoting
