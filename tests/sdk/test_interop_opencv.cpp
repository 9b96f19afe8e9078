// perspecta/interop/opencv.hpp: the views share the SDK objects' memory.
#include <gtest/gtest.h>

#include "perspecta/interop/opencv.hpp"

using namespace perspecta;

TEST(InteropOpenCv, ImageViewsShareThePixels) {
  ColorImage rgb(4, 3);
  rgb.at(2, 1, 0) = 7;
  rgb.at(2, 1, 2) = 9;
  const cv::Mat m = interop::as_mat(rgb);
  EXPECT_EQ(m.type(), CV_8UC3);
  EXPECT_EQ(m.cols, 4);
  EXPECT_EQ(m.rows, 3);
  EXPECT_EQ(m.data, rgb.data.data());
  EXPECT_EQ(m.at<cv::Vec3b>(1, 2)[0], 7);
  EXPECT_EQ(m.at<cv::Vec3b>(1, 2)[2], 9);
  DepthImage depth(5, 2);
  depth.at(4, 1) = 1.25f;
  const cv::Mat d = interop::as_mat(depth);
  EXPECT_EQ(d.type(), CV_32FC1);
  EXPECT_EQ(d.at<float>(1, 4), 1.25f);
  GrayImage gray(2, 2);
  gray.at(1, 0) = 200;
  EXPECT_EQ(interop::as_mat(gray).at<std::uint8_t>(0, 1), 200);
}

TEST(InteropOpenCv, CloudPointsAreAnNBy3View) {
  PointCloud c;
  c.points = {Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(4, 5, 6)};
  const cv::Mat m = interop::points_as_mat(c);
  EXPECT_EQ(m.rows, 2);
  EXPECT_EQ(m.cols, 3);
  EXPECT_EQ(m.at<float>(1, 0), 4.f);
  EXPECT_EQ(m.at<float>(0, 2), 3.f);
  EXPECT_EQ(static_cast<const void*>(m.data), static_cast<const void*>(c.points.data()));
}
