// The one error type of model and scenario loading: it names the file, line, column and field.
#pragma once

#include <stdexcept>
#include <string>

namespace allmin {

// A position in a source file; line and column are 1-based, 0 when unknown.
struct SourceLoc {
  int line = 0;
  int column = 0;
};

class ModelError : public std::runtime_error {
 public:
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

}  // namespace allmin
