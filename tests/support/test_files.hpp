// Helpers shared by the model tests: paths of the test data and temporary model files.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace allmin::test {

inline std::string data_path(const std::string& relative) {
  return std::string(ALLMIN_TEST_DATA_DIR) + "/" + relative;
}

inline std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Writes `text` to a fresh file in the test's temporary folder and returns its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const std::string file = testing::TempDir() + "/" + name;
  std::ofstream(file) << text;
  return file;
}

// `text` with the one occurrence of `from` replaced by `to` (fails the test if not exactly one).
inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

}  // namespace allmin::test
