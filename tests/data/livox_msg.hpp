// livox_ros_driver/CustomMsg as the Livox driver generates it, declared here by hand so that the
// tests can write Livox bags without the Livox package (the importer reads such messages by the
// definition stored in the bag, never by this header).
#pragma once

#include <ros/message_traits.h>
#include <ros/serialization.h>
#include <std_msgs/Header.h>

#include <array>
#include <cstdint>
#include <vector>

namespace livox_test {

struct CustomPoint {
  std::uint32_t offset_time = 0;  ///< ns since timebase
  float x = 0, y = 0, z = 0;
  std::uint8_t reflectivity = 0, tag = 0, line = 0;
};

struct CustomMsg {
  std_msgs::Header header;
  std::uint64_t timebase = 0;  ///< ns
  std::uint32_t point_num = 0;
  std::uint8_t lidar_id = 0;
  std::array<std::uint8_t, 3> rsvd{};
  std::vector<CustomPoint> points;
};

inline const char* kCustomMsgDefinition =
    "# Livox publish pointcloud msg format.\n\n"
    "Header header             # ROS standard message header\n"
    "uint64 timebase           # The time of first point\n"
    "uint32 point_num          # Total number of pointclouds\n"
    "uint8  lidar_id           # Lidar device id number\n"
    "uint8[3]  rsvd            # Reserved use\n"
    "CustomPoint[] points      # Pointcloud data\n\n"
    "================================================================================\n"
    "MSG: std_msgs/Header\n"
    "uint32 seq\ntime stamp\nstring frame_id\n\n"
    "================================================================================\n"
    "MSG: livox_ros_driver/CustomPoint\n"
    "# Livox costom pointcloud format.\n\n"
    "uint32 offset_time      # offset time relative to the base time\n"
    "float32 x               # X axis, unit:m\n"
    "float32 y               # Y axis, unit:m\n"
    "float32 z               # Z axis, unit:m\n"
    "uint8 reflectivity      # reflectivity, 0~255\n"
    "uint8 tag               # livox tag\n"
    "uint8 line              # laser number in lidar\n";

}  // namespace livox_test

namespace ros {
namespace message_traits {
template <>
struct MD5Sum<livox_test::CustomMsg> {
  static const char* value() { return "e4d6829bdfe657cb6c21a746c86b21a6"; }
  static const char* value(const livox_test::CustomMsg&) { return value(); }
};
template <>
struct DataType<livox_test::CustomMsg> {
  static const char* value() { return "livox_ros_driver/CustomMsg"; }
  static const char* value(const livox_test::CustomMsg&) { return value(); }
};
template <>
struct Definition<livox_test::CustomMsg> {
  static const char* value() { return livox_test::kCustomMsgDefinition; }
  static const char* value(const livox_test::CustomMsg&) { return value(); }
};
}  // namespace message_traits
namespace serialization {
template <>
struct Serializer<livox_test::CustomPoint> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& s, T m) {
    s.next(m.offset_time);
    s.next(m.x);
    s.next(m.y);
    s.next(m.z);
    s.next(m.reflectivity);
    s.next(m.tag);
    s.next(m.line);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};
template <>
struct Serializer<livox_test::CustomMsg> {
  template <typename Stream, typename T>
  inline static void allInOne(Stream& s, T m) {
    s.next(m.header);
    s.next(m.timebase);
    s.next(m.point_num);
    s.next(m.lidar_id);
    s.next(m.rsvd[0]);
    s.next(m.rsvd[1]);
    s.next(m.rsvd[2]);
    s.next(m.points);
  }
  ROS_DECLARE_ALLINONE_SERIALIZER
};
}  // namespace serialization
}  // namespace ros
