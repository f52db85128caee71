// Per-point times of real recordings: which field holds them, in which unit, relative to what.
//   names:  t (dynobs, Ouster), time (Velodyne), timestamp (livox_ros_driver2), offset_time (Livox
//           CustomMsg), in that order of preference
//   units:  s, ms, us, ns: given (--time-field NAME:UNIT) or inferred once per recording from the
//           field's span over a frame, which must fit the frame period
//   origin: relative to the frame's stamp, or absolute (then the stamp is subtracted)
// No time field: every point is taken at the frame's stamp (no motion correction within a frame).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dynobs/io/pcd.hpp"

namespace dynobs::io {

/// A --time-field request: a field name and, optionally, its unit's factor to seconds.
struct TimeFieldSpec {
  std::string name;             ///< field name; "none": ignore any time field (all points at 0)
  std::optional<double> scale;  ///< seconds per unit (1, 1e-3, 1e-6, 1e-9); empty: infer
};

/// Parses "NAME", "NAME:UNIT" (UNIT s | ms | us | µs | ns) or "none"; throws
/// std::invalid_argument naming the text.
TimeFieldSpec parse_time_field(const std::string& text);

/// The field names tried, in order, when no --time-field is given.
const std::vector<std::string>& time_field_names();

/// How the per-point times of one recording are read (decided once, from its first frames).
struct TimeDecoding {
  std::string field;      ///< "" = no time field: every time is 0
  double scale = 1.0;     ///< seconds per unit of the field
  bool absolute = false;  ///< the field holds absolute times: the frame stamp is subtracted
  bool inferred = false;  ///< the unit was inferred (not given)
  std::string summary;    ///< one line saying what was decided, for the user
};

/// Decides how times are read from sample frames (clouds with their stamps) of a recording whose
/// frames are `frame_period` s apart. Throws std::runtime_error naming `source` when the asked
/// field is missing, or when no unit makes the field's span fit a frame.
TimeDecoding decide_time_decoding(const std::vector<PcdCloud>& frames,
                                  const std::vector<double>& stamps, double frame_period,
                                  const std::optional<TimeFieldSpec>& spec,
                                  const std::string& source);

/// Per-point times (s since `stamp`) of `cloud`. Throws std::runtime_error naming `source` for
/// non-finite times and for times more than two frame periods away from the frame.
std::vector<float> decode_times(const PcdCloud& cloud, double stamp, double frame_period,
                                const TimeDecoding& decoding, const std::string& source);

}  // namespace dynobs::io
