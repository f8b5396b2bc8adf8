#pragma once
// Typed reads of scene keys. Each read states the key's unit, default and
// meaning once; the same records produce docs/config.md and the resolved
// configuration stored in every run file. Bad values throw capsim::Error
// naming origin, key, value and what was expected; nothing is clamped.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config_source.hpp"

namespace capsim {

struct KeySpec {
  std::string key;
  std::string unit;
  std::string default_text;
  std::string expected;
  std::string meaning;
};

// The shortest of %.10g ... %.17g that reads back as the same double: the
// resolved configuration in run.h5 must give a restarted run the very same
// numbers; docs/config.md prints defaults with it.
std::string format_number(double v);

// Allowed interval of a number; open or closed at each end.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = true;
  bool hi_open = true;
  bool contains(double v) const;
  std::string describe() const;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, true}; }
  static Range above(double x) { return {x, std::numeric_limits<double>::infinity(), true, true}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  static Range half_open(double a, double b) { return {a, b, true, false}; }  // (a, b]
};

class KeyReader {
 public:
  explicit KeyReader(ConfigSource& source) : source_(source) {}

  double number(const std::string& key, double def, const std::string& unit, Range range, const std::string& meaning);
  // A number that may be left unset (the default text says what happens then).
  std::optional<double> optional_number(const std::string& key, const std::string& unit, Range range,
                                        const std::string& default_text, const std::string& meaning);
  long integer(const std::string& key, long def, long lo, long hi, const std::string& unit, const std::string& meaning);
  bool boolean(const std::string& key, bool def, const std::string& meaning);

  // One of a fixed set of words, mapped to an enum; no magic integers.
  template <typename E>
  E choice(const std::string& key, E def, const std::vector<std::pair<std::string, E>>& words,
           const std::string& meaning);

  // Throws for a value that is fine alone but contradicts another key.
  [[noreturn]] void inconsistent(const std::string& key, const std::string& other, const std::string& expected) const;
  // Throws for any key that no read asked for (a typo or an unknown key).
  void reject_unknown_keys() const;

  const std::vector<KeySpec>& specs() const { return specs_; }
  // "key = value" lines of every key as resolved, grouped by section.
  std::string resolved_ini() const;

 private:
  [[noreturn]] void fail(const std::string& key, const ConfigEntry& e, const std::string& expected) const;
  void record(KeySpec spec, std::string resolved);

  ConfigSource& source_;
  std::vector<KeySpec> specs_;
  std::vector<std::pair<std::string, std::string>> resolved_;
};

template <typename E>
E KeyReader::choice(const std::string& key, E def, const std::vector<std::pair<std::string, E>>& words,
                    const std::string& meaning) {
  std::string allowed, def_word;
  for (const auto& [w, v] : words) {
    allowed += (allowed.empty() ? "" : " | ") + w;
    if (v == def) def_word = w;
  }
  E value = def;
  std::string word = def_word;
  if (const ConfigEntry* e = source_.take(key)) {
    bool found = false;
    for (const auto& [w, v] : words)
      if (w == e->value) {
        value = v;
        word = w;
        found = true;
      }
    if (!found) fail(key, *e, "one of: " + allowed);
  }
  record({key, "-", def_word, allowed, meaning}, word);
  return value;
}

}  // namespace capsim
