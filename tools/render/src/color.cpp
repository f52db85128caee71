#include "dynobs/render/color.hpp"

namespace dynobs::render {

Rgb color_for(PointLabel label) {
  switch (label) {
    case PointLabel::Ground:
      return colors::kGround;
    case PointLabel::Static:
      return colors::kStatic;
    case PointLabel::Dynamic:
      return colors::kDynamic;
    case PointLabel::Uncertain:
      return colors::kUncertain;
    case PointLabel::Noise:
      return colors::kNoise;
  }
  return colors::kNoise;
}

Rgb color_for(ObjectLabel label) {
  switch (label) {
    case ObjectLabel::Static:
      return colors::kStatic;
    case ObjectLabel::Dynamic:
      return colors::kDynamic;
    case ObjectLabel::Uncertain:
      return colors::kUncertain;
  }
  return colors::kUncertain;
}

Rgb color_for_gt(std::int32_t gt_label) {
  if (gt_label == kGtGround) return colors::kGround;
  if (gt_label == kGtStatic) return colors::kStatic;
  if (gt_label >= 1) return colors::kDynamic;
  return colors::kNoise;
}

}  // namespace dynobs::render
