#include "dynobs/bag/bag_io.hpp"

#include <nav_msgs/Odometry.h>
#include <pcl_conversions/pcl_conversions.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynobs/bag/ros_msg.hpp"
#include "dynobs/io/pcl_cloud.hpp"
#include "dynobs/util/atomic_file.hpp"

namespace dynobs::bag {

namespace {

constexpr const char* kCustomMsg = "livox_ros_driver/CustomMsg";

// Opens a bag for reading; rosbag's exceptions become errors naming the file.
void open_read(rosbag::Bag& bag, const std::string& path) {
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot open as a ROS 1 bag (" + e.what() + ")");
  }
}

ros::Time ros_time(double s) {
  if (!(s >= 0) || !std::isfinite(s))
    throw std::invalid_argument("time " + std::to_string(s) + " s cannot be a ROS time (>= 0)");
  return ros::Time(s);
}

// The time a message is filed under in the bag (rosbag refuses times before TIME_MIN).
ros::Time record_time(double s) {
  const ros::Time t = ros_time(s);
  return t < ros::TIME_MIN ? ros::TIME_MIN : t;
}

Pose pose_of(double t, const geometry_msgs::Point& p, const geometry_msgs::Quaternion& q) {
  Pose out;
  out.t = t;
  out.p = Eigen::Vector3d(p.x, p.y, p.z);
  out.q = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized();
  return out;
}

// A CustomMsg decoded by its stored definition into x y z offset_time reflectivity tag line.
BagCloud custom_cloud(const rosbag::MessageInstance& m, const MsgSchema& schema) {
  std::vector<std::uint8_t> bytes(m.size());
  ros::serialization::OStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
  m.write(stream);
  const MsgColumns c = decode(schema, bytes.data(), bytes.size());
  BagCloud out;
  out.stamp = static_cast<double>(c.u64("timebase") / 1000000000ULL) +
              1e-9 * static_cast<double>(c.u64("timebase") % 1000000000ULL);
  const auto frame = c.strings.find("header.frame_id");
  if (frame != c.strings.end() && !frame->second.empty()) out.frame_id = frame->second.front();
  const auto& x = c.at("points.x");
  const auto& y = c.at("points.y");
  const auto& z = c.at("points.z");
  const std::size_t n = x.size();
  if (y.size() != n || z.size() != n) throw std::runtime_error("points.x, y, z differ in length");
  out.cloud.points.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.cloud.points.emplace_back(static_cast<float>(x[i]), static_cast<float>(y[i]),
                                  static_cast<float>(z[i]));
  const struct {
    const char* name;
    char type;
    int size;
  } fields[] = {
      {"offset_time", 'U', 4}, {"reflectivity", 'U', 1}, {"tag", 'U', 1}, {"line", 'U', 1}};
  for (const auto& f : fields) {
    const auto it = c.numbers.find(std::string("points.") + f.name);
    if (it == c.numbers.end()) continue;
    out.cloud.fields.push_back(io::PcdField{f.name, f.type, f.size, it->second});
  }
  // Drop invalid points as a PCD reader would (PCL marks them with NaN).
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; ++i)
    if (out.cloud.points[i].allFinite()) keep.push_back(i);
  if (keep.size() != n) {
    io::PcdCloud k;
    for (std::size_t i : keep) k.points.push_back(out.cloud.points[i]);
    for (auto& f : out.cloud.fields) {
      io::PcdField g{f.name, f.type, f.size, {}};
      for (std::size_t i : keep) g.values.push_back(f.values[i]);
      k.fields.push_back(std::move(g));
    }
    out.cloud = std::move(k);
  }
  return out;
}

}  // namespace

std::vector<TopicInfo> bag_topics(const std::string& path) {
  rosbag::Bag bag;
  open_read(bag, path);
  rosbag::View view(bag);
  std::vector<TopicInfo> out;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const TopicInfo& t) { return t.topic == c->topic; });
    if (it == out.end()) out.push_back(TopicInfo{c->topic, c->datatype, 0});
  }
  for (const rosbag::MessageInstance& m : view)
    for (TopicInfo& t : out)
      if (t.topic == m.getTopic()) ++t.messages;
  std::sort(out.begin(), out.end(),
            [](const TopicInfo& a, const TopicInfo& b) { return a.topic < b.topic; });
  return out;
}

void read_clouds(const std::string& path, const std::string& topic,
                 const std::function<void(BagCloud&&)>& fn) {
  rosbag::Bag bag;
  open_read(bag, path);
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::unique_ptr<MsgSchema> custom;
  std::size_t k = 0;
  for (const rosbag::MessageInstance& m : view) {
    const std::string where = path + ": " + topic + " message " + std::to_string(k++);
    BagCloud cloud;
    try {
      if (m.getDataType() == "sensor_msgs/PointCloud2") {
        const auto msg = m.instantiate<sensor_msgs::PointCloud2>();
        if (!msg) throw std::runtime_error("not a readable sensor_msgs/PointCloud2 (md5 differs)");
        pcl::PCLPointCloud2 pc;
        pcl_conversions::toPCL(*msg, pc);
        cloud.stamp = msg->header.stamp.toSec();
        cloud.frame_id = msg->header.frame_id;
        cloud.cloud = io::from_pcl(pc, where);
      } else if (m.getDataType() == kCustomMsg) {
        if (!custom) custom = std::make_unique<MsgSchema>(kCustomMsg, m.getMessageDefinition());
        cloud = custom_cloud(m, *custom);
      } else {
        throw std::runtime_error("type " + m.getDataType() +
                                 " (expected sensor_msgs/PointCloud2 or " + kCustomMsg + ")");
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    fn(std::move(cloud));
  }
  if (k == 0) throw std::runtime_error(path + ": no messages on topic " + topic);
}

std::vector<BagPose> read_poses(const std::string& path, const std::string& topic,
                                const std::string& tf_parent, const std::string& tf_child) {
  rosbag::Bag bag;
  open_read(bag, path);
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  std::vector<BagPose> out;
  std::size_t k = 0;
  for (const rosbag::MessageInstance& m : view) {
    const std::string where = path + ": " + topic + " message " + std::to_string(k++);
    if (const auto odom = m.instantiate<nav_msgs::Odometry>()) {
      out.push_back(BagPose{pose_of(odom->header.stamp.toSec(), odom->pose.pose.position,
                                    odom->pose.pose.orientation),
                            odom->header.frame_id, odom->child_frame_id});
    } else if (const auto tf = m.instantiate<tf2_msgs::TFMessage>()) {
      for (const auto& t : tf->transforms) {
        if (t.child_frame_id != tf_child || (!tf_parent.empty() && t.header.frame_id != tf_parent))
          continue;
        geometry_msgs::Point p;
        p.x = t.transform.translation.x;
        p.y = t.transform.translation.y;
        p.z = t.transform.translation.z;
        out.push_back(BagPose{pose_of(t.header.stamp.toSec(), p, t.transform.rotation),
                              t.header.frame_id, t.child_frame_id});
      }
    } else {
      throw std::runtime_error(where + ": type " + m.getDataType() +
                               " (expected nav_msgs/Odometry or tf2_msgs/TFMessage)");
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const BagPose& a, const BagPose& b) { return a.pose.t < b.pose.t; });
  return out;
}

// ---------------------------------------------------------------- writer

struct BagWriter::Impl {
  util::AtomicFile file;
  rosbag::Bag bag;
  bool open = true;
  explicit Impl(const std::string& path) : file(path) {
    try {
      bag.open(file.temp_path(), rosbag::bagmode::Write);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": cannot write a ROS 1 bag (" + e.what() + ")");
    }
  }
  template <typename M>
  void write(const std::string& topic, double stamp, const M& msg) {
    bag.write(topic, record_time(stamp), msg);
  }
};

BagWriter::BagWriter(const std::string& path) : impl_(std::make_unique<Impl>(path)) {}

BagWriter::~BagWriter() {
  if (impl_ && impl_->open) impl_->bag.close();  // the temporary is removed by AtomicFile
}

void BagWriter::cloud(const std::string& topic, double stamp, const std::string& frame_id,
                      const io::PcdCloud& cloud) {
  io::check_pcd_cloud(topic, cloud);
  sensor_msgs::PointCloud2 msg;
  pcl_conversions::fromPCL(io::to_pcl(cloud), msg);
  msg.header.stamp = ros_time(stamp);
  msg.header.frame_id = frame_id;
  impl_->write(topic, stamp, msg);
}

void BagWriter::odometry(const std::string& topic, const Pose& pose, const std::string& parent,
                         const std::string& child) {
  nav_msgs::Odometry msg;
  msg.header.stamp = ros_time(pose.t);
  msg.header.frame_id = parent;
  msg.child_frame_id = child;
  msg.pose.pose.position.x = pose.p.x();
  msg.pose.pose.position.y = pose.p.y();
  msg.pose.pose.position.z = pose.p.z();
  msg.pose.pose.orientation.w = pose.q.w();
  msg.pose.pose.orientation.x = pose.q.x();
  msg.pose.pose.orientation.y = pose.q.y();
  msg.pose.pose.orientation.z = pose.q.z();
  impl_->write(topic, pose.t, msg);
}

void BagWriter::tf(const Pose& pose, const std::string& parent, const std::string& child) {
  tf2_msgs::TFMessage msg;
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros_time(pose.t);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = pose.p.x();
  t.transform.translation.y = pose.p.y();
  t.transform.translation.z = pose.p.z();
  t.transform.rotation.w = pose.q.w();
  t.transform.rotation.x = pose.q.x();
  t.transform.rotation.y = pose.q.y();
  t.transform.rotation.z = pose.q.z();
  msg.transforms.push_back(t);
  impl_->write("/tf", pose.t, msg);
}

void BagWriter::boxes(const std::string& topic, double stamp, const std::string& frame_id,
                      const std::vector<BagBox>& boxes) {
  visualization_msgs::MarkerArray msg;
  visualization_msgs::Marker clear;
  clear.header.stamp = ros_time(stamp);
  clear.header.frame_id = frame_id;
  clear.action = visualization_msgs::Marker::DELETEALL;
  msg.markers.push_back(clear);
  for (const BagBox& b : boxes) {
    visualization_msgs::Marker m;
    m.header = clear.header;
    m.ns = b.ns;
    m.id = b.id;
    m.type = visualization_msgs::Marker::CUBE;
    m.action = visualization_msgs::Marker::ADD;
    Eigen::Matrix3d axes = b.box.axes;
    if (axes.determinant() < 0) axes.col(2) *= -1;
    const Eigen::Quaterniond q(axes);
    m.pose.position.x = b.box.center.x();
    m.pose.position.y = b.box.center.y();
    m.pose.position.z = b.box.center.z();
    m.pose.orientation.w = q.w();
    m.pose.orientation.x = q.x();
    m.pose.orientation.y = q.y();
    m.pose.orientation.z = q.z();
    m.scale.x = std::max(b.box.size.x(), 1e-3);
    m.scale.y = std::max(b.box.size.y(), 1e-3);
    m.scale.z = std::max(b.box.size.z(), 1e-3);
    m.color.r = b.r;
    m.color.g = b.g;
    m.color.b = b.b;
    m.color.a = b.a;
    msg.markers.push_back(m);
    if (b.text.empty()) continue;
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.ns = b.ns + "_text";
    m.text = b.text;
    m.pose.position.z += 0.5 * b.box.size.z() + 0.2;
    m.pose.orientation = geometry_msgs::Quaternion();
    m.pose.orientation.w = 1;
    m.scale.x = m.scale.y = m.scale.z = 0.3;
    m.color.a = 1;
    msg.markers.push_back(m);
  }
  impl_->write(topic, stamp, msg);
}

void BagWriter::text(const std::string& topic, double stamp, const std::string& text) {
  std_msgs::String msg;
  msg.data = text;
  impl_->write(topic, stamp, msg);
}

void BagWriter::close() {
  impl_->bag.close();
  impl_->open = false;
  impl_->file.commit();
}

}  // namespace dynobs::bag
