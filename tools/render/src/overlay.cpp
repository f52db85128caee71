#include "dynobs/render/overlay.hpp"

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

void add_tracks(Overlay* overlay, const std::vector<Track>& tracks, double arrow_seconds,
                bool include_lost) {
  for (const Track& t : tracks) {
    if (t.lost && !include_lost) continue;
    overlay->boxes.push_back({t.box, colors::kBox});
    const Eigen::Vector3f c = t.box.center.cast<float>();
    if (t.velocity.norm() * arrow_seconds > 1e-3) {
      overlay->arrows.push_back(
          {c, c + (t.velocity * arrow_seconds).cast<float>(), color_for(t.label)});
    }
    const float top = static_cast<float>(0.5 * t.box.size.z()) + 0.15f;
    overlay->labels.push_back(
        {c + Eigen::Vector3f(0, 0, top), "id " + std::to_string(t.id), color_for(t.label)});
  }
}

}  // namespace dynobs::render
