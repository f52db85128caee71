#include "dynobs/render/camera.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "dynobs/util/text.hpp"

namespace dynobs::render {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

double to_number(const std::string& field, const std::string& what, const std::string& text) {
  const auto v = dynobs::text::to_double(field);
  if (!v)
    throw std::invalid_argument("camera \"" + text + "\": " + what + " \"" + field +
                                "\" is not a number");
  return *v;
}

[[noreturn]] void bad_camera(const std::string& text, const std::string& why) {
  throw std::invalid_argument("camera \"" + text + "\": " + why +
                              "; expected chase[:BODY[,DISTANCE,ELEVATION]], "
                              "top[:BODY[,DISTANCE]] or fixed:X,Y,Z,DISTANCE,AZIMUTH,ELEVATION");
}

}  // namespace

CameraSpec parse_camera(const std::string& text) {
  const auto colon = text.find(':');
  const std::string mode = text.substr(0, colon);
  const std::vector<std::string> args = colon == std::string::npos
                                            ? std::vector<std::string>{}
                                            : dynobs::text::split(text.substr(colon + 1), ',');
  CameraSpec spec;
  if (mode == "chase") {
    spec.mode = CameraMode::Chase;
    if (args.size() != 0 && args.size() != 1 && args.size() != 3) {
      bad_camera(text, "chase takes BODY or BODY,DISTANCE,ELEVATION");
    }
    if (!args.empty()) {
      if (args[0].empty()) bad_camera(text, "empty body name");
      spec.body = args[0];
    }
    if (args.size() == 3) {
      spec.distance = to_number(args[1], "distance", text);
      spec.elevation = to_number(args[2], "elevation", text);
    }
  } else if (mode == "top") {
    spec.mode = CameraMode::Top;
    spec.body.clear();
    spec.azimuth = 90.0;  // +x to the right, +y up in the image
    spec.elevation = -90.0;
    if (args.size() > 2) bad_camera(text, "top takes BODY or BODY,DISTANCE");
    if (!args.empty()) {
      if (args[0].empty()) bad_camera(text, "empty body name");
      if (args[0] != "-") spec.body = args[0];
    }
    if (args.size() == 2) spec.distance = to_number(args[1], "distance", text);
  } else if (mode == "fixed") {
    spec.mode = CameraMode::Fixed;
    spec.body.clear();
    if (args.size() != 6) bad_camera(text, "fixed takes exactly 6 numbers");
    spec.lookat = {to_number(args[0], "x", text), to_number(args[1], "y", text),
                   to_number(args[2], "z", text)};
    spec.distance = to_number(args[3], "distance", text);
    spec.azimuth = to_number(args[4], "azimuth", text);
    spec.elevation = to_number(args[5], "elevation", text);
  } else {
    bad_camera(text, "unknown mode \"" + mode + "\"");
  }
  if (spec.distance < 0.0) bad_camera(text, "distance must be > 0");
  if (spec.elevation < -90.0 || spec.elevation > 90.0) {
    bad_camera(text, "elevation must be in [-90, 90] degrees");
  }
  return spec;
}

ImageSize parse_size(const std::string& text) {
  const auto x = text.find('x');
  auto fail = [&](const std::string& why) -> ImageSize {
    throw std::invalid_argument("size \"" + text + "\": " + why +
                                "; expected WIDTHxHEIGHT, e.g. 1280x720, each 16..8192");
  };
  if (x == std::string::npos) return fail("no 'x'");
  const std::string ws = text.substr(0, x), hs = text.substr(x + 1);
  auto parse_int = [&](const std::string& s) {
    const auto v = dynobs::text::to_int<int>(s);
    if (!v || *v < 0) fail("\"" + s + "\" is not a pixel count");
    return *v;
  };
  ImageSize size{parse_int(ws), parse_int(hs)};
  if (size.width < 16 || size.width > 8192 || size.height < 16 || size.height > 8192) {
    fail("out of range");
  }
  return size;
}

void apply_camera(const CameraSpec& spec, const mjModel* m, const mjData* d, mjvCamera* cam) {
  mjv_defaultCamera(cam);
  cam->type = mjCAMERA_FREE;
  int body = -1;
  if (!spec.body.empty() && spec.mode != CameraMode::Fixed) {
    body = mj_name2id(m, mjOBJ_BODY, spec.body.c_str());
    if (body < 0) {
      throw std::invalid_argument("camera: body \"" + spec.body + "\" is not in the model");
    }
  }
  switch (spec.mode) {
    case CameraMode::Chase: {
      const mjtNum* R = d->xmat + 9 * body;  // row-major body->world rotation
      const double heading = std::atan2(R[3], R[0]) * kRadToDeg;
      for (int i = 0; i < 3; ++i) cam->lookat[i] = d->xpos[3 * body + i];
      cam->distance = spec.distance > 0.0 ? spec.distance : 5.0;
      cam->azimuth = heading + spec.azimuth;
      cam->elevation = spec.elevation;
      break;
    }
    case CameraMode::Top: {
      for (int i = 0; i < 3; ++i) {
        cam->lookat[i] = body >= 0 ? d->xpos[3 * body + i] : m->stat.center[i];
      }
      cam->distance =
          spec.distance > 0.0 ? spec.distance : (body >= 0 ? 12.0 : 1.6 * m->stat.extent);
      cam->azimuth = spec.azimuth;
      cam->elevation = spec.elevation;
      break;
    }
    case CameraMode::Fixed:
      for (int i = 0; i < 3; ++i) cam->lookat[i] = spec.lookat[i];
      cam->distance = spec.distance > 0.0 ? spec.distance : m->stat.extent;
      cam->azimuth = spec.azimuth;
      cam->elevation = spec.elevation;
      break;
  }
}

}  // namespace dynobs::render
