#include <gtest/gtest.h>

#include "perspecta/dds/qos.hpp"
#include "perspecta/dds/ros_names.hpp"
#include "perspecta/errors.hpp"

using namespace perspecta::dds;

TEST(RosNames, TopicGetsTheRtPrefix) {
  EXPECT_EQ(ros_topic_to_dds("/x", "t"), "rt/x");
  EXPECT_EQ(ros_topic_to_dds("/camera/color/image_raw", "t"), "rt/camera/color/image_raw");
}

TEST(RosNames, TopicsRos2WouldRefuseAreErrorsNamingThem) {
  for (const char* bad : {"x", "/", "/a//b", "/a/", "/a b", "/a/1b", ""}) {
    try {
      ros_topic_to_dds(bad, "node dds.publish");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const perspecta::InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("node dds.publish"), std::string::npos) << e.what();
    }
  }
}

TEST(RosNames, TypeBecomesDdsModuleName) {
  EXPECT_EQ(ros_type_to_dds("sensor_msgs/msg/Image"), "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(ros_type_to_dds("perspecta_msgs/msg/PerceptionMatrix"), "perspecta_msgs::msg::dds_::PerceptionMatrix_");
  EXPECT_THROW(ros_type_to_dds("Image"), perspecta::InvalidInput);
  EXPECT_THROW(ros_type_to_dds("sensor_msgs/Image"), perspecta::InvalidInput);
  EXPECT_THROW(ros_type_to_dds("a/msg/"), perspecta::InvalidInput);
}

TEST(Qos, ProfilesAreRos2s) {
  const QosSettings d = QosSettings::from_params("default", "", -1, 1.0, "t");
  EXPECT_TRUE(d.reliable);
  EXPECT_EQ(d.depth, 10);
  const QosSettings s = QosSettings::from_params("sensor_data", "", -1, 1.0, "t");
  EXPECT_FALSE(s.reliable);
  EXPECT_EQ(s.depth, 5);
  const QosSettings l = QosSettings::from_params("lossless", "", -1, 1.0, "t");
  EXPECT_TRUE(l.reliable);
  EXPECT_EQ(l.depth, 0);
  const QosSettings o = QosSettings::from_params("sensor_data", "reliable", 3, 1.0, "t");
  EXPECT_TRUE(o.reliable);
  EXPECT_EQ(o.depth, 3);
  EXPECT_EQ(o.describe(), "reliable, keep last 3");
  EXPECT_THROW(QosSettings::from_params("fast", "", -1, 1.0, "t"), perspecta::InvalidInput);
}
