// Tracker output per frame (tracks.csv): header
// frame,time,id,label,x,y,z,vx,vy,vz,qw,qx,qy,qz,sx,sy,sz  (label: dynamic | uncertain | static).
#pragma once

#include <string>
#include <vector>

#include "dynobs/perception/types.hpp"

namespace dynobs::io {

/// One reported track in one frame.
struct TrackRow {
  int frame = 0;
  double time = 0.0;  ///< s
  Track track;        ///< id, label, box (centre, axes, size), velocity
};

/// The exact header write_tracks() writes.
extern const char* const kTracksHeader;

/// Reads tracks.csv by column name, so any tracker's output in this layout scores. Required:
/// frame,id,x,y,z; optional with defaults: time 0, label dynamic, vx,vy,vz NaN (not reported),
/// qw..qz identity, sx,sy,sz 0. Throws naming file:line:column; a repeated id within a frame is
/// an error. Columns not in the header above (e.g. angular velocity, age) are ignored.
std::vector<TrackRow> read_tracks(const std::string& path);
/// Parses tracks.csv text; `source` names the file in messages.
std::vector<TrackRow> parse_tracks(const std::string& text, const std::string& source);

/// Writes tracks.csv atomically; the quaternion comes from the box axes (a reflection is turned
/// into the same box's rotation by negating the third axis; qw >= 0).
void write_tracks(const std::string& path, const std::vector<TrackRow>& rows);
/// The exact bytes write_tracks() writes.
std::string format_tracks(const std::vector<TrackRow>& rows);

/// Parses "dynamic" | "uncertain" | "static"; false otherwise.
bool parse_object_label(const std::string& text, ObjectLabel& label);

/// The rotation quaternion (qw >= 0) of box axes that may be a reflection or slightly skewed.
Eigen::Quaterniond axes_to_quaternion(const Eigen::Matrix3d& axes);

}  // namespace dynobs::io
