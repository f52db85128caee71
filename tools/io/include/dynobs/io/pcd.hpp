// PCD v0.7 point clouds (the PCL format), read and written through PCL's PCD reader and writer
// (pcl::io), behind a strict header check that names the file and the problem.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "dynobs/perception/types.hpp"

namespace dynobs::io {

/// One per-point field besides x y z. Values are held as double (exact for every int32/uint32).
struct PcdField {
  std::string name;
  char type = 'I';             ///< 'F' floating point, 'I' signed integer, 'U' unsigned integer
  int size = 4;                ///< bytes per value: F 4|8, I/U 1|2|4|8
  std::vector<double> values;  ///< one per point
};

/// A point cloud with arbitrary named fields: what a PCD file holds.
struct PcdCloud {
  std::vector<Eigen::Vector3f> points;  ///< x y z (always F4 when written)
  std::vector<PcdField> fields;         ///< written after x y z, in this order
  /// The field called `name`, or nullptr.
  const PcdField* find(const std::string& name) const;
};

/// The DATA section encodings (PCL's three).
enum class PcdEncoding { Binary, Ascii, BinaryCompressed };

/// Throws std::invalid_argument naming `path` for bad field names, types, sizes or values.
void check_pcd_cloud(const std::string& path, const PcdCloud& cloud);

/// Writes `cloud` atomically; throws std::invalid_argument for bad field names, sizes or values.
void write_pcd_cloud(const std::string& path, const PcdCloud& cloud,
                     PcdEncoding encoding = PcdEncoding::Binary);

/// Reads a binary, binary_compressed or ASCII PCD file (any field order, type and size). Points
/// with non-finite x, y or z (PCL's "invalid point") are dropped. Throws naming the file for bad
/// headers (POINTS is required, as PCL requires it), missing x y z, sizes the file cannot hold
/// (checked before anything is allocated), and truncated or corrupt data.
PcdCloud read_pcd_cloud(const std::string& path);

/// Writes a scan as binary PCD with fields `x y z t line label` (F4 F4 F4 F4 U1 I4, packed).
/// Empty `time`/`line` are written as zeros; an empty `label` omits the label field.
void write_pcd(const std::string& path, const Scan& scan,
               PcdEncoding encoding = PcdEncoding::Binary);

/// Reads a scan: x y z required; t, line, label optional (absent: time 0, line 0, label empty).
/// `index` and `stamp` are left 0 (the recording index sets them).
Scan read_pcd(const std::string& path);

/// Writes points plus named int32 per-point fields (I4), e.g. stage labels for --dump-stages.
void write_pcd_labels(const std::string& path, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::pair<std::string, std::vector<std::int32_t>>>& fields,
                      PcdEncoding encoding = PcdEncoding::Binary);

}  // namespace dynobs::io
