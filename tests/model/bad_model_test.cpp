// Every file in tests/data/bad/ breaks one rule of the model format. Loading it must fail with
// one ModelError line that names the file, the line the file's header gives, and the expected
// message. The headers are written by tests/data/bad/make_bad_models.py from where it made
// the edit, independently of the loader.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "allmin/model_file/load_model.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

struct BadCase {
  std::string file;
  std::string expect;
  int line = 0;
};

std::vector<BadCase> bad_cases() {
  std::vector<BadCase> cases;
  for (const auto& entry : std::filesystem::directory_iterator(test::data_path("bad"))) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = test::read_text(entry.path().string());
    std::smatch match;
    BadCase c;
    c.file = entry.path().string();
    if (std::regex_search(text, match, std::regex("# expect: (.*)\n"))) c.expect = match[1];
    if (std::regex_search(text, match, std::regex("# line: (\\d+)\n")))
      c.line = std::stoi(match[1]);
    cases.push_back(c);
  }
  std::sort(cases.begin(), cases.end(), [](auto& a, auto& b) { return a.file < b.file; });
  return cases;
}

class BadModel : public testing::TestWithParam<BadCase> {};

TEST_P(BadModel, FailsWithOneClearError) {
  const BadCase& c = GetParam();
  ASSERT_FALSE(c.expect.empty()) << c.file << " has no '# expect:' header";
  try {
    load_model(c.file);
    FAIL() << c.file << " loaded without error";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), c.file);
    EXPECT_EQ(e.line(), c.line) << what;
    EXPECT_NE(what.find(c.expect), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    EXPECT_LT(what.size(), c.file.size() + 400) << "echoes too much: " << what.substr(0, 500);
    const std::string prefix =
        c.line > 0 ? c.file + ":" + std::to_string(c.line) + ":" : c.file + ":";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
  }
}

TEST(BadModelFiles, EveryErrorClassOfTheIssueHasAFile) {
  // The classes named by the foundation issue; each must be covered by a file.
  const std::vector<std::string> required = {"unknown_key",
                                             "missing_mass",
                                             "wrong_type_mass",
                                             "wrong_unit",
                                             "nan_mass",
                                             "negative_mass",
                                             "negative_length",
                                             "inertia_not_positive_definite",
                                             "inertia_triangle",
                                             "unknown_parent_body",
                                             "duplicate_body",
                                             "duplicate_joint",
                                             "duplicate_dof",
                                             "duplicate_muscle",
                                             "unknown_dof",
                                             "two_parents",
                                             "cycle",
                                             "range_reversed",
                                             "unreachable_path_body",
                                             "empty_path",
                                             "yaml_syntax"};
  for (const auto& name : required) {
    EXPECT_TRUE(std::filesystem::exists(test::data_path("bad/" + name + ".yaml"))) << name;
  }
}

TEST(BadModelFiles, EveryInputTextClassOfIssue21HasAFile) {
  // Documents, tags, echoed values, suggestions without case, absurd geometry.
  const std::vector<std::string> required = {"second_document",
                                             "second_document_syntax_error",
                                             "empty_first_document",
                                             "null_document",
                                             "unknown_tag",
                                             "binary_tag",
                                             "control_characters",
                                             "long_value",
                                             "long_key",
                                             "unknown_dof_case",
                                             "absurd_deflection_center",
                                             "absurd_path_point",
                                             "absurd_body_length",
                                             "absurd_joint_location",
                                             "absurd_root_position"};
  for (const auto& name : required) {
    EXPECT_TRUE(std::filesystem::exists(test::data_path("bad/" + name + ".yaml"))) << name;
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadModel, testing::ValuesIn(bad_cases()),
                         [](const testing::TestParamInfo<BadCase>& param_info) {
                           return std::filesystem::path(param_info.param.file).stem().string();
                         });

}  // namespace
}  // namespace allmin
