#include "allmin/model_file/yaml_reader.hpp"
#include "allmin/model_file/edit_distance.hpp"

#include <yaml-cpp/eventhandler.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace allmin::yaml {
namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return echo(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "no value";
  }
}

}  // namespace

SourceLoc loc_of(const YAML::Node& node) {
  if (!node.IsDefined()) return {};
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

namespace {

// YAML's line breaks (CR LF, CR, LF; YAML 1.2 section 5.4) as LF: yaml-cpp knows only LF, and
// reads a file with CR-only line endings as one line (a model starting with a comment is then
// "empty"). Line numbers stay those an editor shows.
std::string normalise_line_breaks(std::string text) {
  size_t out = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r') {
      text[out++] = '\n';
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
    } else {
      text[out++] = text[i];
    }
  }
  text.resize(out);
  return text;
}

SourceLoc loc_of(const YAML::Mark& mark) {
  return {mark.line + 1, mark.column + 1};
}

// A pass over the file's parse events, before the tree is built: it finds the starts of the
// documents (an allmin file holds one; yaml-cpp's Load would silently drop the others, even
// when they are not valid YAML), whether the first is empty, and explicit tags. Neither format
// uses tags: a tag (`!foo 3`, `!!binary ...`, even the standard `!!str`) would be ignored by the
// readers, so it is refused where it stands. The non-specific tag `!` of quoted text is not one.
class DocumentCheck : public YAML::EventHandler {
 public:
  explicit DocumentCheck(const std::string& file) : file_(file) {}
  std::vector<YAML::Mark> starts;  // of each document
  bool first_empty = false;        // the first document is null: `---` alone, `~`, `null`

  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    events_ = 0;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {
    if (starts.size() == 1 && events_++ == 0) first_empty = true;
  }
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override { ++events_; }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                const std::string& value) override {
    check_tag(mark, tag);
    if (starts.size() == 1 && events_++ == 0 && tag == "?" && is_null(value)) first_empty = true;
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    check_tag(mark, tag);
    ++events_;
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    check_tag(mark, tag);
    ++events_;
  }
  void OnMapEnd() override {}

 private:
  static bool is_null(const std::string& value) {
    return value == "~" || value == "null" || value == "Null" || value == "NULL";
  }
  void check_tag(const YAML::Mark& mark, const std::string& tag) const {
    // "?": no tag; "!": the non-specific tag of quoted text (or a bare `!`).
    if (tag == "?" || tag == "!" || tag.empty() || starts.size() > 1) return;
    const std::string standard = "tag:yaml.org,2002:";
    const std::string shown = tag.starts_with(standard) ? "!!" + tag.substr(standard.size()) : tag;
    throw ModelError(file_, loc_of(mark), "",
                     "YAML tag " + echo(shown) + " is not supported (allmin files use no tags)");
  }
  const std::string& file_;
  int events_ = 0;
};

[[noreturn]] void second_document(const std::string& file, const DocumentCheck& check) {
  std::string message = "a second YAML document starts here; an allmin file holds one document";
  if (check.first_empty) {
    message += " (the first, at line " + std::to_string(check.starts[0].line + 1) + ", is empty)";
  }
  throw ModelError(file, loc_of(check.starts[1]), "", message);
}

// The document checks of DocumentCheck; a syntax error becomes a ModelError, unless a second
// document has started: that is the error then, even if its text is not valid YAML.
void check_documents(const std::string& file, const std::string& text) {
  std::istringstream in(text);
  DocumentCheck check(file);
  try {
    YAML::Parser parser(in);
    while (check.starts.size() < 2 && parser.HandleNextDocument(check)) {
    }
  } catch (const YAML::Exception& e) {
    if (check.starts.size() > 1) second_document(file, check);
    SourceLoc loc;
    if (!e.mark.is_null()) loc = loc_of(e.mark);
    throw ModelError(file, loc, "", "YAML syntax error: " + e.msg);
  }
  if (check.starts.size() > 1) second_document(file, check);
  if (check.starts.empty()) {
    throw ModelError(file, {}, "", "the file is empty (no YAML document, only blanks or comments)");
  }
  if (check.first_empty) {
    throw ModelError(file, loc_of(check.starts[0]), "",
                     "the YAML document is empty (null), expected a mapping of key: value");
  }
}

}  // namespace

YAML::Node load_file(const std::string& file) {
  std::error_code error;
  if (std::filesystem::is_directory(file, error)) {
    throw ModelError(file, {}, "", "is a directory, not a model file");
  }
  if (!std::filesystem::exists(file, error) && !error) {
    throw MissingFileError(file, {}, "", "cannot open file (no such file)", file);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ModelError(file, {}, "", "cannot open file");
  std::stringstream raw;
  raw << in.rdbuf();
  return load_text(file, raw.str());
}

YAML::Node load_text(const std::string& source, const std::string& raw_text) {
  const std::string text = normalise_line_breaks(raw_text);
  check_documents(source, text);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLoc loc;
    if (!e.mark.is_null()) loc = loc_of(e.mark);
    throw ModelError(source, loc, "", "YAML syntax error: " + e.msg);
  }
}

void Reader::fail(SourceLoc loc, const std::string& field, const std::string& message) const {
  throw ModelError(file_, loc, field, message);
}

void Reader::fail_missing(const YAML::Node& node, const std::string& field, const std::string& path,
                          const std::string& message) const {
  throw MissingFileError(file_, loc_of(node), field,
                         message.empty() ? "no file " + echo(path, kPathEchoLimit) : message, path);
}

std::vector<double> Reader::numbers(const YAML::Node& node, const std::string& field,
                                    size_t n) const {
  if (!node.IsSequence() || node.size() != n) {
    fail(node, field,
         "expected a list of " + std::to_string(n) + " numbers, got " + describe(node));
  }
  std::vector<double> values;
  for (size_t i = 0; i < n; ++i) {
    values.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
  }
  return values;
}

double Reader::number(const YAML::Node& node, const std::string& field) const {
  double value = 0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    fail(node, field,
         "expected a number, got " + describe(node) + " (units are set once, in `units`)");
  }
  if (!std::isfinite(value)) fail(node, field, "must be finite, got " + echo_bare(node.Scalar()));
  return value;
}

double Reader::positive(const YAML::Node& node, const std::string& field) const {
  const double value = number(node, field);
  if (!(value > 0)) fail(node, field, "must be positive, got " + echo_bare(node.Scalar()));
  return value;
}

double Reader::non_negative(const YAML::Node& node, const std::string& field) const {
  const double value = number(node, field);
  if (value < 0) fail(node, field, "must not be negative, got " + echo_bare(node.Scalar()));
  return value;
}

std::string Reader::string(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) fail(node, field, "expected a text value, got " + describe(node));
  return node.Scalar();
}

std::string Reader::name(const YAML::Node& node, const std::string& field) const {
  std::string value = string(node, field);
  const auto allowed = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  };
  if (value.empty() || std::isdigit(static_cast<unsigned char>(value[0])) || value[0] == '-' ||
      !std::all_of(value.begin(), value.end(), allowed)) {
    fail(node, field,
         "invalid name " + echo(value) +
             ": use letters, digits, '_' and '-', starting with a letter or '_'");
  }
  return value;
}

Vec2 Reader::vec2(const YAML::Node& node, const std::string& field) const {
  const auto v = numbers(node, field, 2);
  return {v[0], v[1]};
}

Vec3 Reader::vec3(const YAML::Node& node, const std::string& field) const {
  const auto v = numbers(node, field, 3);
  return {v[0], v[1], v[2]};
}

std::string Reader::choice(const YAML::Node& node, const std::string& field,
                           const std::vector<std::string>& choices) const {
  const std::string value = string(node, field);
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(node, field, "unknown value " + echo(value) + " (expected one of: " + list + ")");
}

void Reader::require_sequence(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence()) fail(node, field, "expected a list, got " + describe(node));
}

MapReader::MapReader(const Reader& reader, const YAML::Node& node, std::string field,
                     std::vector<std::string> allowed)
    : reader_(reader), field_(std::move(field)), loc_(loc_of(node)) {
  if (!node.IsMap()) {
    reader_.fail(node, field_.empty() ? "(top level)" : field_,
                 "expected a mapping of key: value, got " + describe(node));
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string();
    if (key.empty()) reader_.fail(it->first, field_, "keys must be plain text");
    if (find(key) != nullptr) {
      reader_.fail(it->first, this->field(key), "duplicate key " + echo(key));
    }
    entries_.push_back({key, it->second, loc_of(it->first)});
  }
  if (allowed.empty()) return;
  for (const auto& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    std::string message = "unknown key " + echo(e.key);
    // A key added to a file's mapping (a scenario override: no position of its own) is most
    // often a misspelling of one the file has: those are suggested too.
    const bool added = e.key_loc.line == 0 && loc_.line > 0;
    std::vector<std::string> candidates;
    for (const auto& k : allowed)
      if (added || !has(k)) candidates.push_back(k);
    const std::string best = closest_name(e.key, candidates);  // at most two edits away
    if (!best.empty()) {
      message += " (did you mean '" + best + "'?)";
    } else {
      std::string list;
      for (const auto& k : allowed) list += (list.empty() ? "" : ", ") + k;
      message += " (allowed here: " + list + ")";
    }
    reader_.fail(e.key_loc, this->field(e.key), message);
  }
}

MapReader::Entry* MapReader::find(std::string_view key) {
  for (auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

const MapReader::Entry* MapReader::find(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::string MapReader::field(std::string_view key) const {
  return field_.empty() ? std::string(key) : field_ + "." + std::string(key);
}

bool MapReader::has(std::string_view key) const {
  return find(key) != nullptr;
}

YAML::Node MapReader::required(std::string_view key) {
  const Entry* e = find(key);
  if (e == nullptr) reader_.fail(loc_, field(key), "missing required field");
  return e->value;
}

YAML::Node MapReader::optional(std::string_view key) {
  const Entry* e = find(key);
  return e == nullptr ? YAML::Node(YAML::NodeType::Null) : e->value;
}

}  // namespace allmin::yaml
