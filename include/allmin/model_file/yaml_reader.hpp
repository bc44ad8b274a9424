// Strict reading of YAML nodes with errors that name file, line, column and field.
// Shared by the model and (later) scenario parsers; the only place besides the parsers that
// sees yaml-cpp, so the engine never depends on it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "allmin/model/model.hpp"
#include "allmin/model_file/model_error.hpp"

namespace allmin::yaml {

SourceLoc loc_of(const YAML::Node& node);

// Reads and parses a YAML file; a missing file or a syntax error becomes a ModelError.
YAML::Node load_file(const std::string& file);
// Parses YAML text as load_file does a file's (any line break, one document, no tags, not
// empty); `source` names it in errors.
YAML::Node load_text(const std::string& source, const std::string& text);

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(SourceLoc loc, const std::string& field, const std::string& message) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    fail(loc_of(node), field, message);
  }

  // `node` names a file, `path`, that does not exist: a MissingFileError with `message`
  // (default: "no file 'PATH'").
  [[noreturn]] void fail_missing(const YAML::Node& node, const std::string& field,
                                 const std::string& path, const std::string& message = "") const;

  double number(const YAML::Node& node, const std::string& field) const;
  double positive(const YAML::Node& node, const std::string& field) const;
  double non_negative(const YAML::Node& node, const std::string& field) const;
  std::string string(const YAML::Node& node, const std::string& field) const;
  // A name used as an identity (columns, exports): letters, digits, '_' and '-', starting with
  // a letter or '_'.
  std::string name(const YAML::Node& node, const std::string& field) const;
  Vec2 vec2(const YAML::Node& node, const std::string& field) const;
  Vec3 vec3(const YAML::Node& node, const std::string& field) const;
  // One of `choices`; the error lists them.
  std::string choice(const YAML::Node& node, const std::string& field,
                     const std::vector<std::string>& choices) const;
  void require_sequence(const YAML::Node& node, const std::string& field) const;

 private:
  std::vector<double> numbers(const YAML::Node& node, const std::string& field, size_t n) const;
  std::string file_;
};

// A YAML mapping read key by key. Construction rejects duplicate keys and keys not in
// `allowed`, with a suggestion when one looks like a typo, so a misspelt key is reported as
// such rather than as the required field it hides. An empty `allowed` accepts any key.
class MapReader {
 public:
  MapReader(const Reader& reader, const YAML::Node& node, std::string field,
            std::vector<std::string> allowed);

  bool has(std::string_view key) const;
  YAML::Node required(std::string_view key);
  YAML::Node optional(std::string_view key);  // null node when absent
  std::string field(std::string_view key) const;
  SourceLoc loc() const { return loc_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    SourceLoc key_loc;
  };
  Entry* find(std::string_view key);
  const Entry* find(std::string_view key) const;

  const Reader& reader_;
  std::string field_;
  SourceLoc loc_;
  std::vector<Entry> entries_;
};

}  // namespace allmin::yaml
