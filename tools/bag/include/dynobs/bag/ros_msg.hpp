// ROS 1 messages read by the definition a bag stores with them (the gendeps text of `rosbag info
// -d`), so that a type whose package is not installed (livox_ros_driver/CustomMsg) can be read.
// A message decodes into columns: one per primitive leaf, named by its path ("timebase",
// "header.stamp", "points.x"); array elements append to their columns in order.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace dynobs::bag {

/// One field of a message type.
struct MsgField {
  std::string name;
  std::string type;  ///< primitive name, or the full name of a message type ("pkg/Type")
  int array = 0;     ///< 0: scalar, -1: variable-length array, N > 0: fixed array of N
  bool primitive = true;
};

/// A message type and the types it uses, parsed from a bag's message definition.
class MsgSchema {
 public:
  /// Parses the definition of `type` ("pkg/Type"); throws std::runtime_error naming the type and
  /// the line for unknown or malformed field lines.
  MsgSchema(const std::string& type, const std::string& definition);
  /// The fields of `type` (the main type if ""); throws if it is unknown.
  const std::vector<MsgField>& fields(const std::string& type = "") const;
  /// The main type.
  const std::string& type() const { return type_; }

 private:
  std::string type_;
  std::map<std::string, std::vector<MsgField>> types_;
};

/// A decoded message: primitive leaves as columns of doubles (time and duration in seconds;
/// 64-bit integers rounded to double), strings as columns of strings.
struct MsgColumns {
  std::map<std::string, std::vector<double>> numbers;
  std::map<std::string, std::vector<std::string>> strings;
  /// The column at `path`; throws std::runtime_error naming the path if it is absent.
  const std::vector<double>& at(const std::string& path) const;
  /// The single value at `path` (a scalar field).
  double scalar(const std::string& path) const;
  /// The exact unsigned value of a scalar field (a u64 nanosecond time base, say).
  std::uint64_t u64(const std::string& path) const;
  std::map<std::string, std::vector<std::uint64_t>> exact;  ///< uint64/int64/time leaves, exact
};

/// Decodes one serialised message; throws std::runtime_error when the bytes end early or do not
/// end where the message does.
MsgColumns decode(const MsgSchema& schema, const std::uint8_t* data, std::size_t size);

}  // namespace dynobs::bag
