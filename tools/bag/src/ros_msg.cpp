#include "dynobs/bag/ros_msg.hpp"

#include <cstring>
#include <set>
#include <stdexcept>

#include "dynobs/util/text.hpp"

namespace dynobs::bag {

namespace {

// Size in bytes of a fixed-size primitive, 0 for string, -1 for a non-primitive.
int primitive_size(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"bool", 1},    {"int8", 1},  {"uint8", 1},    {"byte", 1},  {"char", 1},   {"int16", 2},
      {"uint16", 2},  {"int32", 4}, {"uint32", 4},   {"int64", 8}, {"uint64", 8}, {"float32", 4},
      {"float64", 8}, {"time", 8},  {"duration", 8}, {"string", 0}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? -1 : it->second;
}

std::string package_of(const std::string& type) {
  const auto slash = type.find('/');
  return slash == std::string::npos ? "" : type.substr(0, slash);
}

// A reader over the message bytes that refuses to read past the end.
struct Cursor {
  const std::uint8_t* p;
  std::size_t left;
  const std::string& type;
  void need(std::size_t n) const {
    if (left < n)
      throw std::runtime_error("message " + type + ": the data ends early (" +
                               std::to_string(left) + " bytes left, " + std::to_string(n) +
                               " needed)");
  }
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    left -= sizeof(T);
    return v;
  }
};

void decode_fields(const MsgSchema& s, const std::string& type, const std::string& prefix,
                   Cursor& c, MsgColumns& out);

void decode_one(const MsgSchema& s, const MsgField& f, const std::string& path, Cursor& c,
                MsgColumns& out) {
  if (!f.primitive) {
    decode_fields(s, f.type, path + ".", c, out);
    return;
  }
  const std::string& t = f.type;
  if (t == "string") {
    const std::uint32_t n = c.get<std::uint32_t>();
    c.need(n);
    out.strings[path].emplace_back(reinterpret_cast<const char*>(c.p), n);
    c.p += n;
    c.left -= n;
    return;
  }
  double v = 0;
  if (t == "time" || t == "duration") {
    const std::uint32_t sec = c.get<std::uint32_t>(), nsec = c.get<std::uint32_t>();
    const std::int64_t s32 = t == "time"
                                 ? static_cast<std::int64_t>(sec)
                                 : static_cast<std::int64_t>(static_cast<std::int32_t>(sec));
    out.exact[path].push_back(static_cast<std::uint64_t>(s32 * 1000000000LL + nsec));
    v = static_cast<double>(s32) + 1e-9 * nsec;
  } else if (t == "bool" || t == "uint8" || t == "byte" || t == "char") {
    v = c.get<std::uint8_t>();
  } else if (t == "int8") {
    v = c.get<std::int8_t>();
  } else if (t == "int16") {
    v = c.get<std::int16_t>();
  } else if (t == "uint16") {
    v = c.get<std::uint16_t>();
  } else if (t == "int32") {
    v = c.get<std::int32_t>();
  } else if (t == "uint32") {
    v = c.get<std::uint32_t>();
  } else if (t == "int64") {
    const auto x = c.get<std::int64_t>();
    out.exact[path].push_back(static_cast<std::uint64_t>(x));
    v = static_cast<double>(x);
  } else if (t == "uint64") {
    const auto x = c.get<std::uint64_t>();
    out.exact[path].push_back(x);
    v = static_cast<double>(x);
  } else if (t == "float32") {
    v = c.get<float>();
  } else {
    v = c.get<double>();
  }
  out.numbers[path].push_back(v);
}

void decode_fields(const MsgSchema& s, const std::string& type, const std::string& prefix,
                   Cursor& c, MsgColumns& out) {
  for (const MsgField& f : s.fields(type)) {
    const std::string path = prefix + f.name;
    std::size_t n = 1;
    if (f.array < 0) n = c.get<std::uint32_t>();
    if (f.array > 0) n = static_cast<std::size_t>(f.array);
    // Each element needs at least one byte: a count beyond the data left is damage, refused
    // before anything of that size is reserved.
    if (f.array != 0 && n > c.left && primitive_size(f.type) != 0) c.need(n);
    for (std::size_t i = 0; i < n; ++i) decode_one(s, f, path, c, out);
  }
}

}  // namespace

MsgSchema::MsgSchema(const std::string& type, const std::string& definition) : type_(type) {
  std::string current = type;
  std::vector<MsgField>* fields = &types_[current];
  int line_no = 0;
  for (const std::string& raw : text::split(definition, '\n')) {
    ++line_no;
    std::string line(raw);
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    line = std::string(text::trim(line));
    if (line.empty()) continue;
    if (line.find_first_not_of('=') == std::string::npos) continue;  // section separator
    if (text::starts_with(line, "MSG:")) {
      current = std::string(text::trim(line.substr(4)));
      fields = &types_[current];
      continue;
    }
    const std::vector<std::string> words = text::split_words(line);
    if (words.size() < 2)
      throw std::runtime_error("message definition of " + type + ": line " +
                               std::to_string(line_no) + ": expected 'TYPE NAME', got '" + line +
                               "'");
    if (line.find('=') != std::string::npos) continue;  // a constant
    MsgField f;
    f.name = words[1];
    std::string t = words[0];
    if (const auto bracket = t.find('['); bracket != std::string::npos) {
      const std::string count = t.substr(bracket + 1, t.size() - bracket - 2);
      f.array = count.empty() ? -1 : text::to_int<int>(count).value_or(0);
      if (t.back() != ']' || f.array == 0)
        throw std::runtime_error("message definition of " + type + ": line " +
                                 std::to_string(line_no) + ": bad array type '" + t + "'");
      t.resize(bracket);
    }
    f.primitive = primitive_size(t) >= 0;
    if (!f.primitive) {
      if (t == "Header") t = "std_msgs/Header";
      if (t.find('/') == std::string::npos) t = package_of(current) + "/" + t;
    }
    f.type = t;
    fields->push_back(f);
  }
  for (const auto& [name, fs] : types_)
    for (const MsgField& f : fs)
      if (!f.primitive && !types_.count(f.type))
        throw std::runtime_error("message definition of " + type + ": type " + name + " uses " +
                                 f.type + ", which the definition does not define");
}

const std::vector<MsgField>& MsgSchema::fields(const std::string& type) const {
  const auto it = types_.find(type.empty() ? type_ : type);
  if (it == types_.end())
    throw std::runtime_error("message definition of " + type_ + ": no type " + type);
  return it->second;
}

const std::vector<double>& MsgColumns::at(const std::string& path) const {
  const auto it = numbers.find(path);
  if (it == numbers.end()) throw std::runtime_error("message has no numeric field '" + path + "'");
  return it->second;
}

double MsgColumns::scalar(const std::string& path) const {
  const auto& v = at(path);
  if (v.size() != 1) throw std::runtime_error("message field '" + path + "' is not a scalar");
  return v.front();
}

std::uint64_t MsgColumns::u64(const std::string& path) const {
  const auto it = exact.find(path);
  if (it == exact.end() || it->second.size() != 1)
    throw std::runtime_error("message has no 64-bit scalar field '" + path + "'");
  return it->second.front();
}

MsgColumns decode(const MsgSchema& schema, const std::uint8_t* data, std::size_t size) {
  MsgColumns out;
  Cursor c{data, size, schema.type()};
  decode_fields(schema, "", "", c, out);
  if (c.left != 0)
    throw std::runtime_error("message " + schema.type() + ": " + std::to_string(c.left) +
                             " bytes left over after the last field (the definition does not "
                             "match the data)");
  return out;
}

}  // namespace dynobs::bag
