// Input text handling (issue 21): line endings, documents, echoed values, suggestions, and the
// scenario's `model` key. The bad files of tests/data/bad (bad_model_test.cpp) hold the cases
// that fit one edited model file; these need bytes, scenarios or the helpers themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "allmin/export/mjcf_export.hpp"
#include "allmin/model_file/edit_distance.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/scenario/scenario.hpp"
#include "test_files.hpp"

namespace allmin {
namespace {

std::string with_line_breaks(const std::string& text, const std::string& line_break) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += line_break;
    } else {
      out += c;
    }
  }
  return out;
}

// Everything a model holds that the MJCF export does not print in full precision.
void expect_same_model(const Model& a, const Model& b) {
  EXPECT_EQ(a.body_names, b.body_names);
  EXPECT_EQ(a.dof_names, b.dof_names);
  EXPECT_EQ(a.muscle_names, b.muscle_names);
  EXPECT_EQ(a.body_mass, b.body_mass);
  EXPECT_EQ(a.dof_range_lower, b.dof_range_lower);
  EXPECT_EQ(a.dof_range_upper, b.dof_range_upper);
  EXPECT_EQ(a.muscle_rigid_length, b.muscle_rigid_length);
  ASSERT_EQ(a.body_com.size(), b.body_com.size());
  for (size_t i = 0; i < a.body_com.size(); ++i) {
    EXPECT_EQ(a.body_com[i], b.body_com[i]) << a.body_names[i];
    EXPECT_EQ(a.body_inertia[i], b.body_inertia[i]) << a.body_names[i];
  }
  ASSERT_EQ(a.joint_location.size(), b.joint_location.size());
  for (size_t i = 0; i < a.joint_location.size(); ++i) {
    EXPECT_EQ(a.joint_location[i], b.joint_location[i]);
    EXPECT_EQ(a.joint_rotation[i], b.joint_rotation[i]);
  }
  // The rest (path points, ellipses, muscle parameters) through the export, with the file
  // names made equal.
  Model b_named = b;
  b_named.source_file = a.source_file;
  EXPECT_EQ(to_mjcf(a), to_mjcf(b_named));
}

TEST(LineEndings, CrLfAndCrOnlyModelsLoadAsTheLfOne) {
  const std::string text = test::read_text(bundled_model_path());
  ASSERT_EQ(text.find('\r'), std::string::npos) << "the bundled model has LF line endings";
  const Model lf = load_model(bundled_model_path());
  for (const std::string line_break : {"\r\n", "\r"}) {
    const std::string name = line_break == "\r" ? "cr.yaml" : "crlf.yaml";
    const Model other = load_model(test::write_temp(name, with_line_breaks(text, line_break)));
    SCOPED_TRACE(name);
    expect_same_model(lf, other);
  }
}

TEST(LineEndings, ErrorsNameTheLineAnEditorShows) {
  // The unknown key of tests/data/bad/unknown_key.yaml, in CR-only and CRLF files.
  const std::string bad = test::read_text(test::data_path("bad/unknown_key.yaml"));
  for (const std::string line_break : {"\r\n", "\r"}) {
    const std::string file = test::write_temp("bad_cr.yaml", with_line_breaks(bad, line_break));
    try {
      load_model(file);
      FAIL() << "no error";
    } catch (const ModelError& e) {
      EXPECT_EQ(e.line(), 36) << e.what();
      EXPECT_NE(std::string(e.what()).find("unknown key 'mas' (did you mean 'mass'?)"),
                std::string::npos)
          << e.what();
    }
  }
}

// The ModelError of loading `text` as a model file.
ModelError model_error(const std::string& text) {
  try {
    load_model(test::write_temp("doc.yaml", text));
  } catch (const ModelError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ModelError("", {}, "", "");
}

TEST(Documents, ASecondDocumentIsAnErrorAtItsStart) {
  const std::string model = test::read_text(test::data_path("good/two_link_arm.yaml"));
  const int lines = static_cast<int>(std::count(model.begin(), model.end(), '\n'));
  // A valid second document, one that is not YAML, one after an explicit end `...`.
  for (const std::string second : {"---\nname: x\n", "--- [\n", "...\n--- !!binary {\n"}) {
    const ModelError e = model_error(model + second);
    EXPECT_EQ(e.line(), lines + 1 + (second[0] == '.' ? 1 : 0)) << e.what();
    EXPECT_EQ(e.message(), "a second YAML document starts here; an allmin file holds one document")
        << e.what();
  }
}

TEST(Documents, EmptyDocumentsSayWhatTheyAre) {
  EXPECT_EQ(model_error("# only a comment\n\n").message(),
            "the file is empty (no YAML document, only blanks or comments)");
  EXPECT_EQ(model_error("").line(), 0);
  for (const std::string text : {"---\n", "# c\n---\n", "~\n", "null\n", "--- # nothing\n"}) {
    const ModelError e = model_error(text);
    EXPECT_EQ(e.message(), "the YAML document is empty (null), expected a mapping of key: value")
        << text;
    EXPECT_EQ(e.line(), text[0] == '#' ? 2 : 1) << text;
  }
  const ModelError e = model_error("# c\n---\n---\nformat: allmin-model/1\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.message(),
            "a second YAML document starts here; an allmin file holds one document (the first, "
            "at line 2, is empty)");
}

TEST(Tags, QuotedTextIsNoTagButEveryExplicitTagIsAnError) {
  const std::string model = test::read_text(test::data_path("good/two_link_arm.yaml"));
  // Quoted scalars carry YAML's non-specific tag `!`: they are plain text values.
  EXPECT_NO_THROW(load_model(test::write_temp(
      "quoted.yaml", test::replace_once(model, "name: two_link_arm", "name: \"two_link_arm\""))));
  for (const std::string tag : {"!foo", "!!binary", "!!str", "!!float", "!<tag:x.org,1:y>"}) {
    const ModelError e = model_error(
        test::replace_once(model, "gravity: [0, 0, -9.81]", "gravity: [0, 0, " + tag + " -9.81]"));
    EXPECT_EQ(e.line(), 6) << e.what();
    EXPECT_EQ(e.column(), 17) << e.what();
    EXPECT_NE(e.message().find("is not supported (allmin files use no tags)"), std::string::npos)
        << e.what();
  }
  // A tag on a mapping or a list, too.
  EXPECT_EQ(model_error(test::replace_once(model, "gravity: [", "gravity: !!seq [")).line(), 6);
}

TEST(Echo, ValuesAreCutAndControlCharactersEscaped) {
  EXPECT_EQ(echo("EF_r"), "'EF_r'");
  EXPECT_EQ(echo("a\nb\tc\x1b[0m\x7f\r"), "'a\\nb\\tc\\x1b[0m\\x7f\\r'");
  const std::string sixty(60, 'x');
  EXPECT_EQ(echo(sixty), "'" + sixty + "'");
  EXPECT_EQ(echo(sixty + "y"), "'" + sixty + "...' (61 bytes)");
  EXPECT_EQ(echo_bare(std::string(3'000'000, '9')), std::string(60, '9') + "... (3000000 bytes)");
  // Never inside a UTF-8 sequence: 59 x then a two-byte letter stays whole.
  EXPECT_EQ(echo(std::string(59, 'x') + "\xc3\xa9" + "z"),
            "'" + std::string(59, 'x') + "\xc3\xa9...' (62 bytes)");
  EXPECT_EQ(escape_control("ok \x01"), "ok \\x01");
}

TEST(Echo, ModelErrorIsOneBoundedLineWhateverItIsGiven) {
  const ModelError e("f\nile.yaml", {3, 4}, std::string(500, 'k') + "\n",
                     "bad " + std::string(5000, 'v') + "\x1b");
  const std::string what = e.what();
  EXPECT_EQ(what.find('\n'), std::string::npos);
  EXPECT_EQ(what.find('\x1b'), std::string::npos);
  EXPECT_LT(what.size(), 1300u);
  EXPECT_EQ(what.rfind("f\\nile.yaml:3:4: error: kkk", 0), 0u) << what;
  EXPECT_TRUE(what.ends_with("... (5005 bytes)")) << what;
  EXPECT_EQ(e.message().size(), 5005u);  // the message itself is kept whole
}

TEST(Suggestions, SameFamilyAndCaseInsensitiveMatchesFirst) {
  const Model model = load_model(bundled_model_path());
  const std::vector<std::string>& muscles = model.muscle_names;
  // SF_r is one edit from LSF_r, LSF two, but LSF is the name of the same family.
  EXPECT_EQ(closest_name("LSF_r", muscles), "LSF");
  EXPECT_EQ(closest_name("CSF_l", muscles), "CSF");
  EXPECT_EQ(closest_name("ef_r", muscles), "EF_r");
  EXPECT_EQ(closest_name("EF_R", muscles), "EF_r");
  EXPECT_EQ(closest_name("sabd_L", muscles), "SAbd_l");
  EXPECT_EQ(closest_name("EF_x", muscles), "EF_r");  // family first, then file order
  EXPECT_EQ(closest_name("SF_", muscles), "SF_r");
  EXPECT_EQ(closest_name("quadriceps", muscles), "");
  // A match but for case beats a nearer-looking one.
  EXPECT_EQ(closest_name("Mass", {"mas", "mass"}), "mass");
  EXPECT_EQ(nearest_names("EF_x", muscles), (std::vector<std::string>{"EF_r", "EF_l"}));
  EXPECT_EQ(did_you_mean("LSF_r", muscles), " (did you mean 'LSF'?)");
  EXPECT_EQ(did_you_mean(std::string(1000, 'a'), muscles), "");
}

// A scenario file next to the test's temporary files; `body` follows `format`.
std::string scenario_file(const std::string& name, const std::string& body) {
  return test::write_temp(name, "format: allmin-scenario/1\n" + body);
}

ModelError scenario_error(const std::string& file) {
  try {
    load_scenario(file);
  } catch (const ModelError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << file;
  return ModelError("", {}, "", "");
}

TEST(ScenarioInput, MusclesAreSuggestedByFamilyAndWithoutCase) {
  const ModelError stimulation =
      scenario_error(scenario_file("stim.yaml", "duration: 0.1\nstimulation: {LSF_r: 0.1}\n"));
  EXPECT_EQ(stimulation.line(), 3) << stimulation.what();
  EXPECT_EQ(stimulation.message(), "no muscle named 'LSF_r' (did you mean 'LSF'?)");
  const ModelError controller = scenario_error(scenario_file(
      "ctrl.yaml", "duration: 0.1\ncontrollers:\n  - {kind: lambda, muscles: [ef_r]}\n"));
  EXPECT_EQ(controller.message(), "no muscle named 'ef_r' (did you mean 'EF_r'?)");
}

TEST(ScenarioInput, AnEmptyModelNamesTheField) {
  const std::string file = scenario_file("empty_model.yaml", "model: \"\"\nduration: 0.1\n");
  const ModelError e = scenario_error(file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.field(), "model");
  EXPECT_EQ(e.message(), "is empty: give a model file or 'bundled'");
  // A folder is named as such, at the field.
  const ModelError folder = scenario_error(scenario_file("folder_model.yaml", "model: .\n"));
  EXPECT_EQ(folder.line(), 2);
  EXPECT_EQ(folder.field(), "model");
  EXPECT_NE(folder.message().find("is a directory, not a model file"), std::string::npos);
}

TEST(ScenarioInput, MissingFilesAreMissingFileErrors) {
  EXPECT_THROW(load_scenario("/nonexistent/scenario.yaml"), MissingFileError);
  const std::string file = scenario_file("missing_model.yaml", "model: nope.yaml\n");
  try {
    load_scenario(file);
    FAIL() << "no error";
  } catch (const MissingFileError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.field(), "model");
    EXPECT_EQ(e.path(), (std::filesystem::path(file).parent_path() / "nope.yaml").string());
  }
  EXPECT_THROW(load_scenario(scenario_file("missing_csv.yaml",
                                           "duration: 0.1\nstimulation: {file: nope.csv}\n")),
               MissingFileError);
}

TEST(ScenarioInput, ScenarioFilesGetTheDocumentChecksToo) {
  const ModelError e =
      scenario_error(scenario_file("two_docs.yaml", "duration: 0.1\n---\nduration: 0.2\n"));
  EXPECT_EQ(e.line(), 3);
  const std::string cr = test::write_temp(
      "cr_scenario.yaml", "# a comment\rformat: allmin-scenario/1\rduration: 0.1\rbogus: 1\r");
  EXPECT_EQ(scenario_error(cr).line(), 4);
}

}  // namespace
}  // namespace allmin
