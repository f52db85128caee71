#include "dynobs/perception/types.hpp"

namespace dynobs {

const char* to_string(ObjectLabel label) {
  switch (label) {
    case ObjectLabel::Static:
      return "static";
    case ObjectLabel::Dynamic:
      return "dynamic";
    case ObjectLabel::Uncertain:
      return "uncertain";
  }
  return "?";
}

const char* to_string(PointLabel label) {
  switch (label) {
    case PointLabel::Ground:
      return "ground";
    case PointLabel::Static:
      return "static";
    case PointLabel::Dynamic:
      return "dynamic";
    case PointLabel::Uncertain:
      return "uncertain";
    case PointLabel::Noise:
      return "noise";
  }
  return "?";
}

}  // namespace dynobs
