#pragma once
// Configuration as plain structs, loaded from YAML and printed back by one visitor.
//
// A config struct names every field once:
//
//   struct EngineConfig {
//     double thrust_lbf = 3500.0;
//     double isp_s = 306.0;
//     template <class A> void visit(A& a) {
//       a.field("thrust_lbf", thrust_lbf, "vacuum thrust [lbf]");
//       a.check(thrust_lbf > 0, "must be positive");
//       a.field("isp_s", isp_s, "specific impulse [s]");
//     }
//   };
//
// cfg::Loader fills it from a YAML node: a key the struct does not name, a value of the wrong
// type, or a failed check is a cfg::Error naming the file, the dotted key path and the reason.
// cfg::Dumper writes the struct back as YAML with every default filled in, so a logged run can
// be rerun exactly. Defaults live in the member initialisers.
//
// An enum field is read and printed by name. The enum's own header names its values once, in
// declaration order (values 0..N-1), with a function found by argument-dependent lookup:
//
//   enum class Family { above, below, both };
//   constexpr auto enum_names(Family) { return cfg::names("above", "below", "both"); }
//
// A value not in the list is "FILE: key.path: must be one of above, below, both".
#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace cfg {

class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string key_path, std::string reason)
      : std::runtime_error(file + ": " + (key_path.empty() ? std::string("(top level)") : key_path) +
                           ": " + reason),
        file_(std::move(file)), key_path_(std::move(key_path)), reason_(std::move(reason)) {}
  const std::string& file() const { return file_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, key_path_, reason_;
};

// The names of an enum's values 0..N-1, for its `enum_names` function (see the top of the file).
template <class... S>
constexpr std::array<std::string_view, sizeof...(S)> names(S... s) {
  return {std::string_view(s)...};
}

// An enum whose header declares `enum_names(E)`.
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { enum_names(e)[0] } -> std::convertible_to<std::string_view>;
};

template <NamedEnum E>
constexpr std::string_view name_of(E e) {
  constexpr auto n = enum_names(E{});
  const auto i = static_cast<std::size_t>(e);
  return i < n.size() ? n[i] : std::string_view("?");
}

// The value named `s`; false when no value has that name.
template <NamedEnum E>
constexpr bool parse_enum(std::string_view s, E& out) {
  constexpr auto n = enum_names(E{});
  for (std::size_t i = 0; i < n.size(); ++i)
    if (n[i] == s) {
      out = static_cast<E>(i);
      return true;
    }
  return false;
}

// "a, b, c": the reason a bad value gives.
template <NamedEnum E>
std::string one_of() {
  std::string r = "must be one of ";
  constexpr auto n = enum_names(E{});
  for (std::size_t i = 0; i < n.size(); ++i) r += (i ? ", " : "") + (n[i].empty() ? std::string("\"\"") : std::string(n[i]));
  return r;
}

namespace detail {
template <class T> struct is_std_array : std::false_type {};
template <class T, std::size_t N> struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T> struct is_std_vector : std::false_type {};
template <class T> struct is_std_vector<std::vector<T>> : std::true_type {};

inline std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
inline const char* type_name(const bool*) { return "a boolean (true/false)"; }
inline const char* type_name(const std::string*) { return "a string"; }
template <class T>
  requires std::is_integral_v<T>
const char* type_name(const T*) { return "an integer"; }
template <class T>
  requires std::is_floating_point_v<T>
const char* type_name(const T*) { return "a number"; }

// Where `text` stops being UTF-8 (RFC 3629: no overlongs, no surrogates, at most U+10FFFF), or
// npos. YAML text is UTF-8, and summary.json is written as UTF-8: a string that is not would
// fail only when the run has finished.
inline std::size_t invalid_utf8_at(const std::string& text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = s[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;
    else if (c >= 0xEE && c <= 0xEF) len = 3;
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;
    else return i;
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned b = s[i + k];
      if (b < (k == 1 ? lo : 0x80u) || b > (k == 1 ? hi : 0xBFu)) return i;
    }
    i += len;
  }
  return std::string::npos;
}
}  // namespace detail

// Loads a struct from a YAML mapping. `file` and `path` locate it for error messages.
class Loader {
 public:
  Loader(YAML::Node node, std::string file, std::string path = "")
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(path_, "expected a mapping of keys");
    check_keys();
  }
  static constexpr bool loading = true;

  template <class T>
  void field(const char* key, T& value, const char* /*doc*/) {
    last_ = detail::join(path_, key);
    seen_.insert(key);
    if (!node_ || node_.IsNull()) return;
    YAML::Node v = node_[key];
    if (!v) return;  // absent: keep the default
    read(v, value, last_);
    check_time_range(key, value, last_);
  }

  template <class S>
  void child(const char* key, S& sub) {
    last_ = detail::join(path_, key);
    seen_.insert(key);
    YAML::Node v = (node_ && node_.IsMap()) ? node_[key] : YAML::Node();
    Loader inner(v ? v : YAML::Node(), file_, last_);
    sub.visit(inner);
    inner.finish();
  }

  // A list of structs: `key: [ {...}, {...} ]`. Absent keeps the default list.
  template <class S>
  void list(const char* key, std::vector<S>& items) {
    last_ = detail::join(path_, key);
    seen_.insert(key);
    if (!node_ || node_.IsNull()) return;
    YAML::Node v = node_[key];
    if (!v) return;
    if (!v.IsSequence()) fail(last_, "expected a list");
    items.clear();
    for (std::size_t i = 0; i < v.size(); ++i) {
      S item{};
      Loader inner(v[i], file_, last_ + "[" + std::to_string(i) + "]");
      item.visit(inner);
      inner.finish();
      items.push_back(std::move(item));
    }
  }

  // A check on the field just visited (or on the struct, for cross-field checks).
  void check(bool ok, const std::string& reason) {
    if (!ok) fail(last_.empty() ? path_ : last_, reason);
  }
  void check_struct(bool ok, const std::string& reason) {
    if (!ok) fail(path_, reason);
  }

  // Unknown keys are errors: a typo must not silently leave a default in place.
  void finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.Scalar();
      if (!seen_.count(k)) fail(detail::join(path_, k), "unknown key");
    }
  }

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw Error(file_, path, reason);
  }

  // A key named in seconds (`_s`) or milliseconds (`_ms`) is a time (docs/CONVENTIONS.md: the
  // unit is in the name), and every time becomes sim::time_ns, int64 nanoseconds, whose range
  // is +-2^63 ns = +-292 years. A bound of 1e9 s (31.7 years) keeps a time, and a time plus a
  // duration, inside it: 1e30 s would otherwise wrap into a negative frame count.
  static constexpr double kMaxTime_s = 1e9;
  template <class T>
  void check_time_range(const std::string& key, const T& value, const std::string& path) const {
    if constexpr (detail::is_std_array<T>::value || detail::is_std_vector<T>::value) {
      for (std::size_t i = 0; i < value.size(); ++i)
        check_time_range(key, value[i], path + "[" + std::to_string(i) + "]");
    } else if constexpr (std::is_floating_point_v<T>) {
      const auto ends = [&](const char* suffix) {
        const std::string sfx(suffix);
        return key.size() > sfx.size() && key.compare(key.size() - sfx.size(), sfx.size(), sfx) == 0;
      };
      const double scale = ends("_s") ? 1.0 : ends("_ms") ? 1e3 : 0.0;
      if (scale > 0 && std::abs(static_cast<double>(value)) > kMaxTime_s * scale)
        fail(path, "must be within +-" + std::string(scale == 1.0 ? "1e9 s" : "1e12 ms") +
                       " (31.7 years): sim time is counted in int64 nanoseconds");
    }
  }

  // Every key a plain name, each once: YAML lets a key be a list or a mapping, and yaml-cpp keeps
  // a repeated key and reads its first value, so a later line would be ignored without a word.
  void check_keys() const {
    if (!node_ || !node_.IsMap()) return;
    std::set<std::string> keys;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar())
        fail(path_, "a key must be a plain name, not a " + std::string(kv.first.IsSequence() ? "list" : "mapping") +
                        " (line " + std::to_string(kv.first.Mark().line + 1) + ")");
      const std::string& k = kv.first.Scalar();
      if (detail::invalid_utf8_at(k) != std::string::npos) fail(path_, "a key is not UTF-8 text");
      if (!keys.insert(k).second)
        fail(detail::join(path_, k), "duplicate key (line " + std::to_string(kv.first.Mark().line + 1) +
                                         "): each key is given once");
    }
  }

  template <class T>
  void read(const YAML::Node& v, T& value, const std::string& path) const {
    if constexpr (detail::is_std_array<T>::value) {
      if (!v.IsSequence() || v.size() != value.size())
        fail(path, "expected a list of " + std::to_string(value.size()) + " values");
      for (std::size_t i = 0; i < value.size(); ++i)
        read(v[i], value[i], path + "[" + std::to_string(i) + "]");
    } else if constexpr (detail::is_std_vector<T>::value) {
      if (!v.IsSequence()) fail(path, "expected a list");
      value.clear();
      for (std::size_t i = 0; i < v.size(); ++i) {
        typename T::value_type x{};
        read(v[i], x, path + "[" + std::to_string(i) + "]");
        value.push_back(x);
      }
    } else if constexpr (NamedEnum<T>) {
      if (!v.IsScalar() || !parse_enum(v.Scalar(), value)) fail(path, one_of<T>());
    } else {
      if (!v.IsScalar()) fail(path, std::string("expected ") + detail::type_name(&value));
      if constexpr (std::is_same_v<T, std::string>) {
        value = v.Scalar();
        if (const std::size_t at = detail::invalid_utf8_at(value); at != std::string::npos)
          fail(path, "is not UTF-8 text (byte " + std::to_string(at) + " of the value)");
      } else {
        const std::string& s = v.Scalar();
        if constexpr (std::is_same_v<T, bool>) {
          if (s != "true" && s != "false")
            fail(path, "expected a boolean (true/false), got '" + s + "'");
          value = (s == "true");
        } else {
          try {
            value = v.as<T>();
          } catch (const YAML::Exception&) {
            fail(path, std::string("expected ") + detail::type_name(&value) + ", got '" + s + "'");
          }
          // Every number finite: no check written as `x > 0` refuses NaN, and an infinity
          // overflows whatever integer it is turned into (a duration into frames).
          if constexpr (std::is_floating_point_v<T>)
            if (!std::isfinite(value)) fail(path, "must be a finite number, got '" + s + "'");
        }
      }
    }
  }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::string last_;
  std::set<std::string> seen_;
};

// Writes a struct as YAML, every field with its current (default or loaded) value.
class Dumper {
 public:
  explicit Dumper(YAML::Emitter& out) : out_(out) {}
  static constexpr bool loading = false;

  template <class T>
  void field(const char* key, const T& value, const char* doc) {
    out_ << YAML::Key << key << YAML::Value;
    write(value);
    if (doc && *doc) out_ << YAML::Comment(doc);
  }
  template <class S>
  void child(const char* key, S& sub) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginMap;
    sub.visit(*this);
    out_ << YAML::EndMap;
  }
  template <class S>
  void list(const char* key, std::vector<S>& items) {
    out_ << YAML::Key << key << YAML::Value << YAML::BeginSeq;
    for (auto& item : items) {
      out_ << YAML::BeginMap;
      item.visit(*this);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }
  void check(bool, const std::string&) {}
  void check_struct(bool, const std::string&) {}

 private:
  template <class T>
  void write(const T& value) {
    if constexpr (detail::is_std_array<T>::value || detail::is_std_vector<T>::value) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (const auto& x : value) write(x);
      out_ << YAML::EndSeq;
    } else if constexpr (NamedEnum<T>) {
      out_ << std::string(name_of(value));
    } else if constexpr (std::is_floating_point_v<T>) {
      out_ << YAML::Precision(17) << value;
    } else {
      out_ << value;
    }
  }
  YAML::Emitter& out_;
};

// Applies one `a.b[2].c=value` override to the YAML tree, creating maps as needed. Whether the
// key exists is for the visitor to judge: an unknown key fails there with its full path.
inline void apply_set(YAML::Node root, const std::string& file, const std::string& set) {
  const auto eq = set.find('=');
  if (eq == std::string::npos || eq == 0) throw cfg::Error(file, set, "--set expects key.path=value");
  const std::string path = set.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(set.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw cfg::Error(file, path, std::string("--set value is not valid YAML: ") + e.what());
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node node = root;
  std::string so_far;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::string key = parts[i];
    int index = -1;
    if (auto lb = key.find('['); lb != std::string::npos) {
      if (key.back() != ']') throw cfg::Error(file, path, "bad index in --set path");
      try {
        index = std::stoi(key.substr(lb + 1, key.size() - lb - 2));
      } catch (const std::exception&) {
        throw cfg::Error(file, path, "bad index in --set path");
      }
      if (index < 0) throw cfg::Error(file, path, "bad index in --set path");
      key = key.substr(0, lb);
    }
    so_far += (so_far.empty() ? "" : ".") + key;
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) throw cfg::Error(file, so_far, "is not a mapping");
    const bool last = i + 1 == parts.size();
    if (index >= 0) {
      YAML::Node seq = node[key];
      if (!seq.IsSequence() || index >= static_cast<int>(seq.size()))
        throw cfg::Error(file, so_far + "[" + std::to_string(index) + "]", "no such list element");
      if (last) {
        seq[static_cast<std::size_t>(index)] = value;
        return;
      }
      node.reset(seq[static_cast<std::size_t>(index)]);
    } else {
      if (last) {
        node[key] = value;
        return;
      }
      YAML::Node child = node[key];
      if (!child.IsDefined() || child.IsNull()) {
        node[key] = YAML::Node(YAML::NodeType::Map);
        child = node[key];
      }
      node.reset(child);
    }
  }
}

// Loads `S` from the YAML mapping at the top of a document.
template <class S>
void load(const YAML::Node& root, const std::string& file, S& s) {
  Loader l(root, file);
  s.visit(l);
  l.finish();
}

template <class S>
std::string dump(S& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  Dumper d(out);
  s.visit(d);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace cfg
