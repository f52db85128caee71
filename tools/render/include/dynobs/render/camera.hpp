// Camera placement for rendered frames: chase a body, look down from the top, or a fixed view.
#pragma once

#include <Eigen/Core>
#include <string>

struct mjModel_;
struct mjData_;
struct mjvCamera_;

namespace dynobs::render {

/// How the camera is placed each frame.
enum class CameraMode {
  Chase,  ///< behind and above `body`, turning with its heading
  Top,    ///< straight down, on `body` if given, else on the whole scene
  Fixed,  ///< `lookat`, `distance`, `azimuth`, `elevation` as given
};

/// A camera specification (MuJoCo's free-camera parameters: azimuth/elevation in degrees,
/// elevation < 0 looks down). distance <= 0 means "choose from the model's extent".
struct CameraSpec {
  CameraMode mode = CameraMode::Chase;
  std::string body = "drone";  ///< tracked body for Chase / Top ("" in Top: whole scene)
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();
  double distance = 0.0;
  double azimuth = 0.0;      ///< deg; for Chase an offset from the body's heading
  double elevation = -20.0;  ///< deg
};

/// Parses a camera string:
///   "chase" | "chase:BODY" | "chase:BODY,DISTANCE,ELEVATION"
///   "top" | "top:BODY" | "top:BODY,DISTANCE"  (BODY may be "-" for the whole scene)
///   "fixed:X,Y,Z,DISTANCE,AZIMUTH,ELEVATION"
/// Throws std::invalid_argument naming the string and what was expected.
CameraSpec parse_camera(const std::string& text);

/// Image size in pixels.
struct ImageSize {
  int width = 0;
  int height = 0;
};

/// Parses "WIDTHxHEIGHT" (e.g. "1280x720"; 16..8192 each). Throws std::invalid_argument.
ImageSize parse_size(const std::string& text);

/// Fills a MuJoCo free camera for this frame from `spec`. Throws std::invalid_argument when the
/// tracked body is not in the model.
void apply_camera(const CameraSpec& spec, const mjModel_* m, const mjData_* d, mjvCamera_* cam);

}  // namespace dynobs::render
