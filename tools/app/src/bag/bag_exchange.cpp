#include "dynobs/app/bag_exchange.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "dynobs/app/progress.hpp"
#include "dynobs/bag/bag_io.hpp"
#include "dynobs/io/gt.hpp"
#include "dynobs/io/recording.hpp"
#include "dynobs/io/tracks_csv.hpp"
#include "dynobs/util/file.hpp"

namespace fs = std::filesystem;

namespace dynobs::app {

namespace {

constexpr const char* kCloudTypes[] = {"sensor_msgs/PointCloud2", "livox_ros_driver/CustomMsg"};

std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// The topic to read: `asked` if given (it must exist), else `preferred` if present, else the one
// topic of one of `types`.
std::string pick_topic(const std::vector<bag::TopicInfo>& topics, const std::string& asked,
                       const std::string& preferred, const std::vector<std::string>& types,
                       const std::string& bag, const std::string& what, const std::string& flag) {
  auto has = [&](const std::string& t) {
    return std::any_of(topics.begin(), topics.end(),
                       [&](const bag::TopicInfo& i) { return i.topic == t; });
  };
  if (!asked.empty()) {
    if (!has(asked)) throw std::runtime_error(bag + ": no topic " + asked);
    return asked;
  }
  if (!preferred.empty() && has(preferred)) return preferred;
  std::vector<std::string> found;
  for (const auto& t : topics)
    if (std::find(types.begin(), types.end(), t.type) != types.end()) found.push_back(t.topic);
  if (found.size() == 1) return found.front();
  std::string list;
  for (const auto& t : topics) list += "\n  " + t.topic + " (" + t.type + ")";
  throw std::runtime_error(bag + ": " + (found.empty() ? "no " : "several ") + what +
                           " topics; choose one with " + flag + ". Topics:" + list);
}

bag::BagBox box_of(int id, const std::string& ns, const Obb& box, float r, float g, float b,
                   const std::string& text) {
  bag::BagBox out;
  out.id = id;
  out.ns = ns;
  out.box = box;
  out.r = r;
  out.g = g;
  out.b = b;
  out.text = text;
  return out;
}

}  // namespace

BagImportResult import_bag(const BagImportOptions& o) {
  const std::vector<bag::TopicInfo> topics = bag::bag_topics(o.bag);
  BagImportResult res;
  res.cloud_topic = pick_topic(topics, o.cloud_topic, "/dynobs/points",
                               {std::begin(kCloudTypes), std::end(kCloudTypes)}, o.bag,
                               "point cloud", "--cloud-topic");
  std::size_t total = 0;
  for (const auto& t : topics)
    if (t.topic == res.cloud_topic) total = t.messages;

  io::RecordingWriter writer(o.out_dir);
  Progress progress("import " + o.bag, static_cast<double>(total), o.progress);
  std::vector<double> stamps;
  bag::read_clouds(o.bag, res.cloud_topic, [&](bag::BagCloud&& c) {
    if (!stamps.empty() && c.stamp <= stamps.back()) {
      res.notes.push_back("cloud at " + fmt(c.stamp) + " s is not after the previous one (" +
                          fmt(stamps.back()) + " s): skipped");
      return;
    }
    if (res.sensor_frame.empty()) res.sensor_frame = c.frame_id;
    writer.write_cloud_frame(static_cast<int>(stamps.size()), c.stamp, c.cloud);
    stamps.push_back(c.stamp);
    progress.update(static_cast<double>(stamps.size()), std::to_string(stamps.size()) + " frames");
  });
  if (stamps.size() > 999999) throw std::runtime_error(o.bag + ": more than 999999 frames");

  // Poses: odometry if there is one such topic, else /tf with the clouds' frame as child.
  std::string pose_topic = o.pose_topic;
  if (pose_topic.empty()) {
    std::vector<std::string> odom;
    for (const auto& t : topics)
      if (t.type == "nav_msgs/Odometry") odom.push_back(t.topic);
    if (std::find(odom.begin(), odom.end(), "/dynobs/odom") != odom.end()) odom = {"/dynobs/odom"};
    if (odom.size() == 1) {
      pose_topic = odom.front();
    } else {
      pose_topic = pick_topic(topics, "", "/tf", {"tf2_msgs/TFMessage"}, o.bag,
                              "pose (nav_msgs/Odometry or /tf)", "--pose-topic");
    }
  }
  res.pose_topic = pose_topic;
  const std::string child = o.tf_child.empty() ? res.sensor_frame : o.tf_child;
  const std::vector<bag::BagPose> bag_poses =
      bag::read_poses(o.bag, pose_topic, o.tf_parent, child);
  if (bag_poses.empty())
    throw std::runtime_error(
        o.bag + ": no poses on " + pose_topic +
        (o.tf_child.empty() && o.tf_parent.empty()
             ? ""
             : " for " + (o.tf_parent.empty() ? std::string("*") : o.tf_parent) + " -> " + child));
  std::vector<Pose> poses;
  std::size_t repeated = 0;
  for (const auto& p : bag_poses) {
    if (!poses.empty() && p.pose.t <= poses.back().t) {
      ++repeated;
      continue;
    }
    poses.push_back(p.pose);
  }
  if (repeated)
    res.notes.push_back(std::to_string(repeated) + " poses at a time already seen were dropped");
  res.world_frame = bag_poses.front().parent;
  res.poses_frame = bag_poses.front().child;
  if (res.poses_frame != res.sensor_frame)
    res.notes.push_back("the poses are of frame '" + res.poses_frame + "', the clouds of '" +
                        res.sensor_frame +
                        "': unless these coincide, give dynobs perceive "
                        "--extrinsic (the pose of '" +
                        res.sensor_frame + "' in '" + res.poses_frame + "')");
  writer.write_poses(poses);

  io::Meta meta;
  meta["source"] = fs::path(o.bag).filename().string();
  meta["cloud_topic"] = res.cloud_topic;
  meta["pose_topic"] = pose_topic;
  meta["world_frame"] = res.world_frame;
  meta["sensor_frame"] = res.sensor_frame;
  meta["poses_frame"] = res.poses_frame;
  if (stamps.size() >= 2) {
    std::vector<double> steps;
    for (std::size_t i = 1; i < stamps.size(); ++i) steps.push_back(stamps[i] - stamps[i - 1]);
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    meta["frame_period"] = fmt(steps[steps.size() / 2]);
  }
  writer.write_meta(meta);
  writer.finish();
  res.frames = stamps.size();
  res.poses = poses.size();
  progress.finish(std::to_string(res.frames) + " frames, " + std::to_string(res.poses) +
                  " poses -> " + o.out_dir);
  return res;
}

BagExportResult export_bag(const BagExportOptions& o) {
  io::ReadOptions raw;
  raw.keep_zero_points = raw.keep_noise = true;
  raw.time_field = io::TimeFieldSpec{"none", {}};  // frames go out as they are on disk
  const io::RecordingReader rec(o.recording, raw);
  BagExportResult res;
  auto meta_or = [&](const char* key, const char* fallback) {
    const auto it = rec.meta().find(key);
    return it == rec.meta().end() || it->second.empty() ? std::string(fallback) : it->second;
  };
  res.world_frame = meta_or("world_frame", "map");
  res.sensor_frame = meta_or("sensor_frame", "lidar");
  const std::string tracks_csv = !o.tracks_csv.empty() ? o.tracks_csv
                                 : fs::exists(fs::path(o.recording) / "tracks.csv")
                                     ? (fs::path(o.recording) / "tracks.csv").string()
                                     : "";
  const std::string labels_dir = !o.labels_dir.empty() ? o.labels_dir
                                 : fs::is_directory(fs::path(o.recording) / "labels")
                                     ? (fs::path(o.recording) / "labels").string()
                                     : "";
  std::map<int, std::vector<bag::BagBox>> track_boxes, gt_boxes;
  std::map<int, double> track_time, gt_time;
  if (!tracks_csv.empty())
    for (const io::TrackRow& r : io::read_tracks(tracks_csv)) {
      const Track& t = r.track;
      const bool dyn = t.label == ObjectLabel::Dynamic, unc = t.label == ObjectLabel::Uncertain;
      track_boxes[r.frame].push_back(box_of(t.id, "tracks", t.box,
                                            dyn   ? 0.1f
                                            : unc ? 1.f
                                                  : 0.6f,
                                            dyn   ? 0.9f
                                            : unc ? 0.8f
                                                  : 0.6f,
                                            dyn ? 0.2f : 0.6f,
                                            std::to_string(t.id) + " " + to_string(t.label)));
      track_time[r.frame] = r.time;
    }
  if (rec.has_gt())
    for (const io::GtRow& r : rec.gt()) {
      Obb box;
      box.center = r.object.center;
      box.axes = r.object.q.normalized().toRotationMatrix();
      box.size = r.object.size;
      gt_boxes[r.frame].push_back(box_of(r.object.id, "gt", box, 0.2f, 0.4f, 1.f,
                                         r.object.cls + (r.object.moving ? " moving" : "")));
      gt_time[r.frame] = r.time;
    }

  bag::BagWriter out(o.out_bag);
  const fs::path meta_file = fs::path(o.recording) / "meta.yaml";
  std::string meta_text =
      "world_frame: " + res.world_frame + "\nsensor_frame: " + res.sensor_frame + "\n";
  if (fs::exists(meta_file)) meta_text += util::read_file(meta_file.string());
  const double t0 = rec.size() ? rec.frames().front().stamp : 0.0;
  out.text("/dynobs/meta", t0, meta_text);
  for (const Pose& p : rec.poses()) {
    out.tf(p, res.world_frame, res.sensor_frame);
    out.odometry("/dynobs/odom", p, res.world_frame, res.sensor_frame);
  }
  Progress progress("export " + o.out_bag, static_cast<double>(rec.size()), o.progress);
  for (std::size_t i = 0; i < rec.size(); ++i) {
    const io::FrameInfo& f = rec.frames()[i];
    out.cloud("/dynobs/points", f.stamp, res.sensor_frame,
              io::read_pcd_cloud(io::frame_path(o.recording, f.frame)));
    char name[32];
    std::snprintf(name, sizeof name, "%06d.pcd", f.frame);
    const fs::path labels = fs::path(labels_dir) / name;
    const double t_end = f.stamp + rec.frame_period();
    if (!labels_dir.empty() && fs::exists(labels)) {
      out.cloud("/dynobs/labelled", t_end, res.world_frame, io::read_pcd_cloud(labels.string()));
      ++res.label_frames;
    }
    if (auto it = track_boxes.find(f.frame); it != track_boxes.end()) {
      out.boxes("/dynobs/tracks", track_time[f.frame], res.world_frame, it->second);
      ++res.track_frames;
    }
    if (auto it = gt_boxes.find(f.frame); it != gt_boxes.end())
      out.boxes("/dynobs/gt", gt_time[f.frame], res.world_frame, it->second);
    progress.update(static_cast<double>(i + 1), "frame " + std::to_string(f.frame));
  }
  out.close();
  res.frames = rec.size();
  res.poses = rec.poses().size();
  progress.finish(std::to_string(res.frames) + " frames -> " + o.out_bag);
  return res;
}

}  // namespace dynobs::app
