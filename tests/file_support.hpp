#pragma once
// Files in tests: a whole file as a string, and an empty folder of the test's own.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace capsim::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// testing::TempDir()/name, emptied.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(testing::TempDir()) / name;
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace capsim::test
