// The one list of muscle parameters (model/muscle_parameters.hpp) against the table of
// docs/model-format.md, the parameter struct and the model file's keys.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "allmin/model/muscle_parameters.hpp"
#include "allmin/model_file/model_spec.hpp"

namespace allmin {
namespace {

std::vector<std::string> documented_rows() {
  std::ifstream in(ALLMIN_DOCS_DIR "/model-format.md");
  EXPECT_TRUE(in) << "cannot read docs/model-format.md";
  std::vector<std::string> rows;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("<!-- muscle-parameters: end", 0) == 0) break;
    if (inside && line.rfind("| `", 0) == 0) rows.push_back(line);
    if (line.rfind("<!-- muscle-parameters: the list", 0) == 0) inside = true;
  }
  return rows;
}

std::string row(const MuscleParameterInfo& p) {
  std::ostringstream s;
  s << "| `" << p.name << "` | " << (p.unit.empty() ? "–" : p.unit) << " | "
    << (p.group == MuscleParameterGroup::specific ? "per muscle"
                                                  : "`muscle_parameters`, `overrides`")
    << " | " << (p.range == MuscleParameterRange::non_negative ? "yes" : "no") << " | " << p.meaning
    << " |";
  return s.str();
}

TEST(MuscleParameters, TheDocumentedTableIsTheList) {
  const std::vector<std::string> documented = documented_rows();
  std::string expected;
  for (const MuscleParameterInfo& p : kMuscleParameters) expected += row(p) + "\n";
  std::string actual;
  for (const std::string& line : documented) actual += line + "\n";
  EXPECT_EQ(actual, expected) << "docs/model-format.md's muscle parameter table differs from "
                                 "src/model/muscle_parameters.hpp; the rows should read:\n"
                              << expected;
}

TEST(MuscleParameters, NineteenDistinctNamesOfWhichFourPerMuscle) {
  EXPECT_EQ(kMuscleParameterCount, 19u);
  std::set<std::string_view> names;
  for (const MuscleParameterInfo& p : kMuscleParameters) names.insert(p.name);
  EXPECT_EQ(names.size(), kMuscleParameterCount);
  // Seed Table 4's columns, in its order.
  EXPECT_EQ(specific_muscle_parameter_names(),
            (std::vector<std::string>{"F_max", "l_CEopt", "dW_asc", "l_SEE0"}));
  EXPECT_EQ(nonspecific_muscle_parameter_names().size(), 15u);
  EXPECT_EQ(sizeof(MuscleParameters), kMuscleParameterCount * sizeof(double));
}

TEST(MuscleParameters, FieldsAndArraysFollowTheList) {
  MuscleParameters p;
  double value = 1;
  for (const MuscleParameterInfo& info : kMuscleParameters) p.*info.field = value++;
  EXPECT_EQ(p.F_max, 1);
  EXPECT_EQ(p.l_SEE0, 4);
  EXPECT_EQ(p.R_SE, 19);
  MuscleParameterArrays arrays;
  arrays.push_back(MuscleParameters{});
  arrays.push_back(p);
  ASSERT_EQ(arrays.size(), 2);
  EXPECT_EQ(arrays.dF_SEE0[1], 17);
  for (const MuscleParameterInfo& info : kMuscleParameters) {
    EXPECT_EQ((arrays.*info.array)[1], p.*info.field) << info.name;
    EXPECT_EQ(arrays[1].*info.field, p.*info.field) << info.name;
    EXPECT_EQ(arrays[0].*info.field, 0) << info.name;
  }
  EXPECT_EQ(muscle_parameter("R_SE").range, MuscleParameterRange::non_negative);
  EXPECT_EQ(muscle_parameter("F_e").range, MuscleParameterRange::positive);
}

}  // namespace
}  // namespace allmin
