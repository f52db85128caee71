#include "dynobs/io/point_time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace dynobs::io {

namespace {

struct Unit {
  const char* name;
  double scale;
};
// Coarsest first: the inference takes the coarsest unit whose span fits the frame.
constexpr Unit kUnits[] = {{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"ns", 1e-9}};

const char* unit_name(double scale) {
  for (const Unit& u : kUnits)
    if (u.scale == scale) return u.name;
  return "?";
}

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  bool empty() const { return lo > hi; }
};

Range range_of(const PcdField& f, const std::string& source) {
  Range r;
  for (std::size_t i = 0; i < f.values.size(); ++i) {
    const double v = f.values[i];
    if (!std::isfinite(v))
      throw std::runtime_error(source + ": time field '" + f.name + "': point " +
                               std::to_string(i) + " has a non-finite time");
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  return r;
}

// True if [lo, hi] (s) lies within two frame periods of the frame [0, period].
bool near_frame(double lo, double hi, double period) {
  return lo >= -2 * period && hi <= 3 * period;
}

}  // namespace

TimeFieldSpec parse_time_field(const std::string& text) {
  TimeFieldSpec spec;
  const auto colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty())
    throw std::invalid_argument("--time-field '" + text + "': expected NAME or NAME:UNIT");
  if (colon == std::string::npos) return spec;
  std::string unit = text.substr(colon + 1);
  if (unit == "µs") unit = "us";
  for (const Unit& u : kUnits)
    if (unit == u.name) spec.scale = u.scale;
  if (!spec.scale)
    throw std::invalid_argument("--time-field '" + text + "': unit '" + text.substr(colon + 1) +
                                "' (expected s, ms, us or ns)");
  return spec;
}

const std::vector<std::string>& time_field_names() {
  static const std::vector<std::string> names = {"t", "time", "timestamp", "offset_time"};
  return names;
}

TimeDecoding decide_time_decoding(const std::vector<PcdCloud>& frames,
                                  const std::vector<double>& stamps, double period,
                                  const std::optional<TimeFieldSpec>& spec,
                                  const std::string& source) {
  TimeDecoding d;
  if (spec && spec->name == "none") {
    d.summary = "time field ignored (--time-field none): every point at its frame's stamp";
    return d;
  }
  const PcdCloud* first = frames.empty() ? nullptr : &frames.front();
  if (spec) {
    if (first && !first->find(spec->name))
      throw std::runtime_error(source + ": --time-field " + spec->name +
                               ": the frames have no field '" + spec->name + "'");
    d.field = spec->name;
  } else if (first) {
    for (const std::string& name : time_field_names())
      if (first->find(name)) {
        d.field = name;
        break;
      }
  }
  if (d.field.empty()) {
    d.summary =
        "no per-point time field (t, time, timestamp or offset_time): every point is taken at "
        "its frame's stamp, so motion within a frame is not corrected (give --time-field NAME:UNIT "
        "if the time has another name)";
    return d;
  }
  // The widest span and the first values over the sample frames decide unit and origin.
  double span = 0, lo = 0, stamp = 0;
  bool seen = false;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const PcdField* f = frames[k].find(d.field);
    if (!f)
      throw std::runtime_error(source + ": some frames lack the time field '" + d.field + "'");
    const Range r = range_of(*f, source);
    if (r.empty()) continue;
    if (!seen || r.hi - r.lo > span) {
      span = r.hi - r.lo;
      lo = r.lo;
      stamp = k < stamps.size() ? stamps[k] : 0.0;
    }
    seen = true;
  }
  const PcdField* f = first->find(d.field);
  const std::string type = std::string(1, f->type) + std::to_string(f->size);
  if (spec && spec->scale) {
    d.scale = *spec->scale;
  } else {
    d.inferred = true;
    bool found = false;
    for (const Unit& u : kUnits)
      if (span * u.scale <= 2 * period) {
        d.scale = u.scale;
        found = true;
        break;
      }
    if (!found)
      throw std::runtime_error(source + ": time field '" + d.field + "' (" + type + ") spans " +
                               num(span) +
                               " units within one frame: too long for any unit "
                               "(s, ms, us, ns) with frames " +
                               num(period) + " s apart; give --time-field " + d.field + ":UNIT");
  }
  const double lo_s = lo * d.scale, hi_s = (lo + span) * d.scale;
  if (seen && !near_frame(lo_s, hi_s, period)) {
    if (near_frame(lo_s - stamp, hi_s - stamp, period)) {
      d.absolute = true;
    } else {
      throw std::runtime_error(
          source + ": time field '" + d.field + "' (" + type + ", read as " + unit_name(d.scale) +
          ") holds " + num(lo_s) + " .. " + num(hi_s) + " s in a frame stamped " + num(stamp) +
          " s: neither relative to the frame nor absolute near its stamp (give --time-field " +
          d.field + ":UNIT, or fix the stamps in frames.csv)");
    }
  }
  // The field's type must resolve the times it holds to 0.1 ms (f32 absolute seconds do not).
  const double magnitude = std::max(std::abs(lo), std::abs(lo + span));
  const double resolution =
      f->type != 'F' ? d.scale : magnitude * d.scale * (f->size == 4 ? 0x1p-23 : 0x1p-52);
  if (seen && resolution > 1e-4)
    throw std::runtime_error(source + ": time field '" + d.field + "' (" + type + ") holds " +
                             num(magnitude * d.scale) + " s, which its type resolves only to " +
                             num(resolution) + " s: per-point times would be wrong");
  d.summary =
      "per-point time from field '" + d.field + "' (" + type + ") in " + unit_name(d.scale) +
      (d.inferred ? " (inferred from its span, " + num(span * d.scale) + " s per frame)"
                  : " (given)") +
      (d.absolute ? ", absolute: the frame stamp is subtracted" : ", relative to the frame stamp");
  return d;
}

std::vector<float> decode_times(const PcdCloud& cloud, double stamp, double period,
                                const TimeDecoding& d, const std::string& source) {
  std::vector<float> out(cloud.points.size(), 0.0f);
  if (d.field.empty()) return out;
  const PcdField* f = cloud.find(d.field);
  if (!f) throw std::runtime_error(source + ": no time field '" + d.field + "'");
  const Range r = range_of(*f, source);
  if (r.empty()) return out;
  const double origin = d.absolute ? stamp : 0.0;
  const double lo = r.lo * d.scale - origin, hi = r.hi * d.scale - origin;
  if (!near_frame(lo, hi, period))
    throw std::runtime_error(source + ": time field '" + d.field + "' gives " + num(lo) + " .. " +
                             num(hi) + " s from the frame stamp " + num(stamp) +
                             " s, more than two frame periods (" + num(period) +
                             " s) outside the frame");
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<float>(f->values[i] * d.scale - origin);
  return out;
}

}  // namespace dynobs::io
