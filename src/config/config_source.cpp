#include "config/config_source.hpp"

#include <boost/program_options.hpp>
#include <fstream>
#include <sstream>

#include "common/error.hpp"

namespace capsim {
namespace po = boost::program_options;
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Boost does the parsing; this scan only recovers the line of each key,
// which Boost does not report, so that errors can name file:line.
std::map<std::string, int> key_lines(const std::string& text) {
  std::map<std::string, int> lines;
  std::istringstream in(text);
  std::string line, section;
  for (int n = 1; std::getline(in, line); ++n) {
    std::string t = trim(line.substr(0, line.find('#')));
    if (t.empty()) continue;
    if (t.front() == '[' && t.back() == ']') {
      section = trim(t.substr(1, t.size() - 2));
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(t.substr(0, eq));
    lines.emplace(section.empty() ? key : section + "." + key, n);
  }
  return lines;
}

}  // namespace

ConfigSource ConfigSource::empty(const std::string& name) {
  ConfigSource s;
  s.name_ = name;
  return s;
}

ConfigSource ConfigSource::from_file(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw Error(path + ": cannot open scene file");
  std::stringstream buffer;
  buffer << file.rdbuf();
  return from_text(buffer.str(), path);
}

ConfigSource ConfigSource::from_text(const std::string& text, const std::string& path) {
  const auto lines = key_lines(text);
  ConfigSource s;
  s.name_ = path;
  po::options_description none;
  std::istringstream in(text);
  po::parsed_options parsed(&none);
  try {
    parsed = po::parse_config_file(in, none, /*allow_unregistered=*/true);
  } catch (const po::error& e) {
    throw Error(path + ": not a valid INI scene file: " + e.what());
  }
  for (const auto& opt : parsed.options) {
    const auto it = lines.find(opt.string_key);
    const std::string origin = path + ":" + (it == lines.end() ? "?" : std::to_string(it->second));
    if (s.entries_.count(opt.string_key))
      throw Error(origin + ": key '" + opt.string_key + "' is given twice");
    if (opt.string_key.find('.') == std::string::npos)
      throw Error(origin + ": key '" + opt.string_key +
                  "' is outside any [section]; expected 'section.key' form, e.g. [fluid] sound_speed");
    s.entries_[opt.string_key] = {opt.value.empty() ? "" : trim(opt.value.front()), origin};
  }
  return s;
}

void ConfigSource::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error("--set '" + assignment + "': expected section.key=value, e.g. --set fluid.sound_speed=100");
  const std::string key = trim(assignment.substr(0, eq));
  if (key.find('.') == std::string::npos)
    throw Error("--set '" + assignment + "': key must be section.key, e.g. fluid.sound_speed");
  entries_[key] = {trim(assignment.substr(eq + 1)), "--set " + key};
}

const ConfigEntry* ConfigSource::take(const std::string& key) {
  auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  it->second.used = true;
  return &it->second;
}

std::vector<std::string> ConfigSource::unused_keys() const {
  std::vector<std::string> keys;
  for (const auto& [k, e] : entries_)
    if (!e.used) keys.push_back(k);
  return keys;
}

}  // namespace capsim
