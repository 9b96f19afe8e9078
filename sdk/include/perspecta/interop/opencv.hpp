// Optional zero-copy views of SDK images and clouds as cv::Mat, for plugins that use
// OpenCV (include only there: the SDK itself does not depend on OpenCV).
//
//   cv::Mat bgr = perspecta::interop::as_mat(frame.rgb);   // CV_8UC3, shares the pixels
//
// A view shares the SDK object's memory: it is valid while the object lives and is not
// resized. Views of const objects must not be written (messages are immutable).
#pragma once

#include <opencv2/core.hpp>

#include "perspecta/image.hpp"
#include "perspecta/messages/point_cloud.hpp"

namespace perspecta::interop {

namespace detail {
template <class T, int C>
cv::Mat view(const Image<T, C>& img, int type) {
  return cv::Mat(img.height, img.width, type, const_cast<T*>(img.data.data()));
}
}  // namespace detail

inline cv::Mat as_mat(const ColorImage& img) { return detail::view(img, CV_8UC3); }   // BGR
inline cv::Mat as_mat(const GrayImage& img) { return detail::view(img, CV_8UC1); }
inline cv::Mat as_mat(const DepthImage& img) { return detail::view(img, CV_32FC1); }  // metres, 0 = invalid

// The cloud's points as an N x 3 CV_32F matrix (x, y, z per row; Eigen::Vector3f is packed).
inline cv::Mat points_as_mat(const PointCloud& cloud) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Eigen::Vector3f is expected to be packed");
  return cv::Mat(int(cloud.points.size()), 3, CV_32FC1, const_cast<Eigen::Vector3f*>(cloud.points.data()));
}

}  // namespace perspecta::interop
