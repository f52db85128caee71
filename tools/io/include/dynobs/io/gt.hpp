// Ground truth per frame and actor (gt.csv): header
// frame,time,id,class,moving,visible_points,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz
// (world frame; box centre, velocity, orientation, full size).
#pragma once

#include <string>
#include <vector>

#include "dynobs/perception/types.hpp"

namespace dynobs::io {

/// One actor in one frame: where and when, and the object.
struct GtRow {
  int frame = 0;
  double time = 0.0;  ///< s
  GtObject object;    ///< id, class, moving, visible points, box, velocity
};

/// The exact header write_gt() writes.
extern const char* const kGtHeader;

/// Reads gt.csv by column name. Required: frame,id,moving,x,y,z; optional with defaults: time 0,
/// class "", visible_points "unknown" (INT_MAX, i.e. visible), vx,vy,vz NaN (unknown), qw..qz
/// identity, sx,sy,sz 0. Throws naming file:line:column; a repeated id within a frame is an error.
std::vector<GtRow> read_gt(const std::string& path);
/// Parses gt.csv text; `source` names the file in messages.
std::vector<GtRow> parse_gt(const std::string& text, const std::string& source);

/// Writes gt.csv atomically with fixed precision (time 9, lengths/velocities 6, quaternion 9).
void write_gt(const std::string& path, const std::vector<GtRow>& rows);
/// The exact bytes write_gt() writes.
std::string format_gt(const std::vector<GtRow>& rows);

}  // namespace dynobs::io
