// The one error type of model and scenario loading: it names the file, line, column and field.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace allmin {

// A position in a source file; line and column are 1-based, 0 when unknown.
struct SourceLoc {
  int line = 0;
  int column = 0;
};

// The longest part of a user's value an error line shows (echo()): enough for any real name,
// number or path, short enough that the line still fits a terminal.
constexpr size_t kEchoLimit = 60;
// Paths are longer (an absolute path in a deep tree): they are cut only when absurd.
constexpr size_t kPathEchoLimit = 300;

// `text` safe for one error line: control characters escaped (\n, \r, \t, \xNN; a raw escape
// sequence could rewrite the terminal, a newline would split the line), the rest unchanged.
std::string escape_control(std::string_view text);

// A user's value as an error line quotes it: 'value', control characters escaped, cut after
// kEchoLimit characters as 'first characters...' (N bytes), so that a multi-megabyte value is
// not copied whole into the message.
std::string echo(std::string_view value, size_t limit = kEchoLimit);
// The same without the quotes, for numbers: first characters... (N bytes).
std::string echo_bare(std::string_view value);

class ModelError : public std::runtime_error {
 public:
  // The line is "FILE:LINE:COLUMN: error: FIELD: MESSAGE", control characters escaped, a field
  // over 120 and a message over 1000 characters cut (a backstop for values not given to echo()).
  ModelError(std::string file, SourceLoc loc, std::string field, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return loc_.line; }
  int column() const { return loc_.column; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  SourceLoc loc_;
  std::string field_;
  std::string message_;
};

// A ModelError for a file that does not exist (a model or scenario file, or the model a
// scenario names): Python raises it as FileNotFoundError (and ModelError).
class MissingFileError : public ModelError {
 public:
  MissingFileError(std::string file, SourceLoc loc, std::string field, std::string message,
                   std::string path)
      : ModelError(std::move(file), loc, std::move(field), std::move(message)),
        path_(std::move(path)) {}
  const std::string& path() const { return path_; }  // the missing file

 private:
  std::string path_;
};

}  // namespace allmin
