#include "allmin/model_file/model_error.hpp"

#include <sstream>

namespace allmin {
namespace {

// "FILE:LINE:COLUMN: error: FIELD: message", the format compilers use, so editors can jump there.
std::string format_error(const std::string& file, SourceLoc loc, const std::string& field,
                         const std::string& message) {
  // A stream rather than operator+: GCC 12 warns falsely (-Wrestrict) on chained appends.
  std::ostringstream text;
  text << file;
  if (loc.line > 0) {
    text << ':' << loc.line;
    if (loc.column > 0) text << ':' << loc.column;
  }
  text << ": error: ";
  if (!field.empty()) text << field << ": ";
  text << message;
  return text.str();
}

}  // namespace

ModelError::ModelError(std::string file, SourceLoc loc, std::string field, std::string message)
    : std::runtime_error(format_error(file, loc, field, message)),
      file_(std::move(file)),
      loc_(loc),
      field_(std::move(field)),
      message_(std::move(message)) {}

}  // namespace allmin
