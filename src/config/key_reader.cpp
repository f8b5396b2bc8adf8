#include "config/key_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "common/error.hpp"

namespace capsim {
namespace {

bool parse_double(const std::string& text, double& out) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

}  // namespace

std::string format_number(double v) {
  char buf[64];
  for (int digits = 10; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

bool Range::contains(double v) const {
  const bool lo_ok = lo_open ? v > lo : v >= lo;
  const bool hi_ok = hi_open ? v < hi : v <= hi;
  return lo_ok && hi_ok;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("a number in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string("a number ") + (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string("a number ") + (hi_open ? "< " : "<= ") + format_number(hi);
  return "a finite number";
}

void KeyReader::fail(const std::string& key, const ConfigEntry& e, const std::string& expected) const {
  throw Error(e.origin + ": " + key + " = '" + e.value + "': expected " + expected);
}

void KeyReader::record(KeySpec spec, std::string resolved) {
  resolved_.emplace_back(spec.key, std::move(resolved));
  specs_.push_back(std::move(spec));
}

double KeyReader::number(const std::string& key, double def, const std::string& unit, Range range,
                         const std::string& meaning) {
  double v = def;
  if (const ConfigEntry* e = source_.take(key)) {
    if (!parse_double(e->value, v)) fail(key, *e, range.describe() + " [" + unit + "]");
    if (!range.contains(v)) fail(key, *e, range.describe() + " [" + unit + "]");
  }
  record({key, unit, format_number(def), range.describe(), meaning}, format_number(v));
  return v;
}

std::optional<double> KeyReader::optional_number(const std::string& key, const std::string& unit, Range range,
                                                 const std::string& default_text, const std::string& meaning) {
  std::optional<double> out;
  if (const ConfigEntry* e = source_.take(key)) {
    double v = 0;
    if (!parse_double(e->value, v) || !range.contains(v)) fail(key, *e, range.describe() + " [" + unit + "]");
    out = v;
  }
  record({key, unit, default_text, range.describe(), meaning}, out ? format_number(*out) : "");
  return out;
}

long KeyReader::integer(const std::string& key, long def, long lo, long hi, const std::string& unit,
                        const std::string& meaning) {
  const std::string expected = "a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  long v = def;
  if (const ConfigEntry* e = source_.take(key)) {
    errno = 0;
    char* end = nullptr;
    v = std::strtol(e->value.c_str(), &end, 10);
    if (e->value.empty() || errno != 0 || end != e->value.c_str() + e->value.size() || v < lo || v > hi)
      fail(key, *e, expected);
  }
  record({key, unit, std::to_string(def), expected, meaning}, std::to_string(v));
  return v;
}

bool KeyReader::boolean(const std::string& key, bool def, const std::string& meaning) {
  bool v = def;
  if (const ConfigEntry* e = source_.take(key)) {
    if (e->value == "true")
      v = true;
    else if (e->value == "false")
      v = false;
    else
      fail(key, *e, "true or false");
  }
  record({key, "-", def ? "true" : "false", "true | false", meaning}, v ? "true" : "false");
  return v;
}

void KeyReader::inconsistent(const std::string& key, const std::string& other, const std::string& expected) const {
  ConfigSource& s = source_;
  auto describe = [&](const std::string& k) {
    std::string value;
    for (const auto& [rk, rv] : resolved_)
      if (rk == k) value = rv;
    const ConfigEntry* e = s.take(k);
    return (e ? e->origin : std::string("default")) + ": " + k + " = '" + value + "'";
  };
  throw Error(describe(key) + " is inconsistent with " + describe(other) + ": expected " + expected);
}

void KeyReader::reject_unknown_keys() const {
  const auto unknown = source_.unused_keys();
  if (unknown.empty()) return;
  std::string msg;
  for (const auto& k : unknown)
    msg += (msg.empty() ? "" : "\n") + source_.entry(k).origin + ": unknown key '" + k +
           "' (see docs/config.md for the keys a scene accepts)";
  throw Error(msg);
}

std::string KeyReader::resolved_ini() const {
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> sections;
  std::vector<std::string> order;
  for (const auto& [key, value] : resolved_) {
    const auto dot = key.find('.');
    const std::string sec = key.substr(0, dot);
    if (!sections.count(sec)) order.push_back(sec);
    sections[sec].emplace_back(key.substr(dot + 1), value);
  }
  std::ostringstream out;
  for (const auto& sec : order) {
    out << "[" << sec << "]\n";
    for (const auto& [k, v] : sections[sec])
      if (!v.empty()) out << k << " = " << v << "\n";
    out << "\n";
  }
  return out.str();
}

}  // namespace capsim
