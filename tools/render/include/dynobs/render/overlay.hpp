// What is drawn over MuJoCo's picture of the world: points, boxes, arrows, labels, HUD text.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dynobs/perception/types.hpp"
#include "dynobs/render/color.hpp"

namespace dynobs::render {

/// An oriented box drawn as a wireframe (12 GL_LINES edges).
struct OverlayBox {
  Obb box;
  Rgb color = colors::kBox;
};

/// A straight arrow (shaft + two head strokes), e.g. a velocity from a box centre.
struct OverlayArrow {
  Eigen::Vector3f from = Eigen::Vector3f::Zero();
  Eigen::Vector3f to = Eigen::Vector3f::Zero();
  Rgb color = colors::kVelocity;
};

/// A text label anchored at a 3-D world position (e.g. a track id).
struct OverlayLabel {
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  std::string text;
  Rgb color{255, 255, 255};
};

/// Everything drawn over one frame, in the world frame. Empty members draw nothing.
struct Overlay {
  std::vector<Eigen::Vector3f> points;  ///< world frame (m)
  std::vector<Rgb> point_colors;        ///< one per point, or empty: all white
  std::vector<OverlayBox> boxes;        ///< perception OBBs (white wireframes)
  std::vector<Obb> gt_boxes;            ///< ground-truth boxes, drawn in colors::kGroundTruth
  std::vector<OverlayArrow> arrows;     ///< velocities
  std::vector<OverlayLabel> labels;     ///< track ids etc.
  std::vector<std::string> hud;         ///< lines of text at the top left
  /// When set, an inset shows the points as seen from this sensor pose (camera along sensor +x,
  /// up along sensor +z, AVIA field of view).
  std::optional<Pose> sensor;

  /// Appends one point with its colour.
  void add_point(const Eigen::Vector3f& p, Rgb c) {
    points.push_back(p);
    point_colors.push_back(c);
  }
  /// Removes everything.
  void clear() { *this = Overlay{}; }
};

/// Which overlay layers are drawn (the viewer toggles these with P, B, G).
struct OverlayLayers {
  bool points = true;
  bool boxes = true;  ///< boxes, arrows and labels
  bool ground_truth = true;
  bool hud = true;
  bool inset = true;
};

/// Appends sensor-frame points transformed to the world by `sensor` (x_w = q x_s + p), coloured
/// by `labels` (one per point; empty: all white). Throws std::invalid_argument on a size mismatch.
void add_sensor_points(Overlay* overlay, const std::vector<Eigen::Vector3f>& sensor_points,
                       const Pose& sensor, const std::vector<PointLabel>& labels = {});

/// Appends world-frame points coloured by `labels` (one per point; empty: all white).
/// Throws std::invalid_argument on a size mismatch.
void add_world_points(Overlay* overlay, const std::vector<Eigen::Vector3f>& world_points,
                      const std::vector<PointLabel>& labels = {});

/// Appends the tracks as videos and the viewer show them: each track that is not static as an OBB
/// wireframe (white if dynamic, as the paper draws them; yellow if uncertain; grey while lost), a
/// velocity arrow from its centre (1 s of motion) and a label "#ID SPEED m/s" above it.
void add_tracks(Overlay* overlay, const std::vector<Track>& tracks);

/// Appends the box of every moving ground-truth object (drawn in colors::kGroundTruth).
void add_ground_truth(Overlay* overlay, const std::vector<GtObject>& objects);

}  // namespace dynobs::render
