// Colours of the paper's figures (Figures 4 and 5): static red, dynamic green, uncertain yellow.
#pragma once

#include <cstdint>

#include "dynobs/perception/types.hpp"

namespace dynobs::render {

/// An 8-bit RGB colour.
struct Rgb {
  std::uint8_t r = 255;
  std::uint8_t g = 255;
  std::uint8_t b = 255;
};

/// Named colours used by the overlay.
namespace colors {
inline constexpr Rgb kStatic{230, 40, 40};        ///< red: static points / objects
inline constexpr Rgb kDynamic{40, 220, 40};       ///< green: dynamic points / objects
inline constexpr Rgb kUncertain{240, 220, 30};    ///< yellow: not yet decided
inline constexpr Rgb kGround{150, 150, 150};      ///< grey: ground points
inline constexpr Rgb kNoise{70, 70, 70};          ///< dark grey: noise points
inline constexpr Rgb kBox{255, 255, 255};         ///< white: OBB wireframes (the paper's look)
inline constexpr Rgb kGroundTruth{40, 160, 255};  ///< blue: ground-truth boxes
inline constexpr Rgb kVelocity{255, 140, 0};      ///< orange: velocity arrows
}  // namespace colors

/// Colour of a per-point perception label.
Rgb color_for(PointLabel label);

/// Colour of a cluster / track label.
Rgb color_for(ObjectLabel label);

/// Colour of a ground-truth point label (kGtGround grey, kGtStatic red, actor ids green).
Rgb color_for_gt(std::int32_t gt_label);

}  // namespace dynobs::render
