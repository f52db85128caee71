// PCL's generic point cloud (pcl::PCLPointCloud2, the layout of PCD files and of ROS
// sensor_msgs/PointCloud2) to and from PcdCloud, fields by name.
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <string>

#include "dynobs/io/pcd.hpp"

namespace dynobs::io {

/// The fields of `cloud` by name: x y z (any float or integer type) become points, every other
/// field (first element when COUNT > 1; padding fields "_" skipped) a PcdField. Points with a
/// non-finite x, y or z (PCL's invalid points) are dropped. Throws naming `source` when x, y or z
/// is missing, a field lies outside the point, or the data is shorter than width * height points.
PcdCloud from_pcl(const pcl::PCLPointCloud2& cloud, const std::string& source);

/// `cloud` as an unorganised PCLPointCloud2 (height 1): x y z as FLOAT32, then each field with
/// its type and size, packed (no padding). The cloud must be valid (see check_pcd_cloud).
pcl::PCLPointCloud2 to_pcl(const PcdCloud& cloud);

/// PCD TYPE/SIZE of a PCL datatype ('F' 4, 'U' 1, ...); throws for an unknown datatype.
std::pair<char, int> pcd_type_of(std::uint8_t pcl_datatype);

/// The PCL datatype of a PCD TYPE/SIZE; throws for an unsupported one.
std::uint8_t pcl_datatype_of(char type, int size);

}  // namespace dynobs::io
