#pragma once
// Raw key/value pairs of a scene, with where each came from (file:line or
// --set), so that every later error can name its origin.
#include <map>
#include <string>
#include <vector>

namespace capsim {

struct ConfigEntry {
  std::string value;
  std::string origin;  // "scene.ini:12" or "--set"
  bool used = false;
};

class ConfigSource {
 public:
  // Parses an INI file (sections become "section.key"). Throws capsim::Error.
  static ConfigSource from_file(const std::string& path);
  // The same from INI text; `name` stands for the file in origins (restart
  // reads the configuration stored in run.h5).
  static ConfigSource from_text(const std::string& text, const std::string& name);
  // An empty source: every key takes its built-in default.
  static ConfigSource empty(const std::string& name = "built-in defaults");

  // "section.key=value" from the command line; replaces a file value.
  void apply_override(const std::string& assignment);

  // Looks a key up and marks it used; nullptr when absent.
  const ConfigEntry* take(const std::string& key);
  // Keys that no reader asked for: unknown keys, reported as errors.
  std::vector<std::string> unused_keys() const;
  const ConfigEntry& entry(const std::string& key) const { return entries_.at(key); }

  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::map<std::string, ConfigEntry> entries_;
};

}  // namespace capsim
