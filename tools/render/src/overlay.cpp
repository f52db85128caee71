#include "dynobs/render/overlay.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace dynobs::render {
namespace {

void check_labels(const char* who, size_t points, size_t labels) {
  if (labels != 0 && labels != points) {
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(labels) + " labels for " +
                                std::to_string(points) +
                                " points (expected one per point, or none)");
  }
}

}  // namespace

void add_sensor_points(Overlay* overlay, const std::vector<Eigen::Vector3f>& sensor_points,
                       const Pose& sensor, const std::vector<PointLabel>& labels) {
  check_labels("add_sensor_points", sensor_points.size(), labels.size());
  const Eigen::Matrix3f R = sensor.q.normalized().toRotationMatrix().cast<float>();
  const Eigen::Vector3f t = sensor.p.cast<float>();
  overlay->points.reserve(overlay->points.size() + sensor_points.size());
  overlay->point_colors.resize(overlay->points.size(), Rgb{});
  for (size_t i = 0; i < sensor_points.size(); ++i) {
    overlay->add_point(R * sensor_points[i] + t, labels.empty() ? Rgb{} : color_for(labels[i]));
  }
}

void add_world_points(Overlay* overlay, const std::vector<Eigen::Vector3f>& world_points,
                      const std::vector<PointLabel>& labels) {
  check_labels("add_world_points", world_points.size(), labels.size());
  overlay->points.reserve(overlay->points.size() + world_points.size());
  overlay->point_colors.resize(overlay->points.size(), Rgb{});
  for (size_t i = 0; i < world_points.size(); ++i) {
    overlay->add_point(world_points[i], labels.empty() ? Rgb{} : color_for(labels[i]));
  }
}

void add_tracks(Overlay* overlay, const std::vector<Track>& tracks) {
  constexpr Rgb kLost{150, 150, 150};
  for (const Track& t : tracks) {
    if (t.label == ObjectLabel::Static) continue;
    const Rgb box = t.lost                            ? kLost
                    : t.label == ObjectLabel::Dynamic ? colors::kBox
                                                      : colors::kUncertain;
    overlay->boxes.push_back({t.box, box});
    const Eigen::Vector3f c = t.box.center.cast<float>();
    overlay->arrows.push_back({c, c + t.velocity.cast<float>(), colors::kVelocity});
    char text[64];
    std::snprintf(text, sizeof text, "#%d %.1f m/s%s", t.id, t.velocity.norm(),
                  t.lost ? " (lost)" : "");
    const float above = 0.6f * static_cast<float>(t.box.size.z()) + 0.2f;
    overlay->labels.push_back({c + Eigen::Vector3f(0, 0, above), text, Rgb{255, 255, 255}});
  }
}

void add_ground_truth(Overlay* overlay, const std::vector<GtObject>& objects) {
  for (const GtObject& g : objects) {
    if (!g.moving) continue;
    Obb b;
    b.center = g.center;
    b.axes = g.q.toRotationMatrix();
    b.size = g.size;
    overlay->gt_boxes.push_back(b);
  }
}

}  // namespace dynobs::render
