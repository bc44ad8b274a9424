#include "allmin/model_file/model_error.hpp"

#include <sstream>

namespace allmin {
namespace {

// Appends `c` as the error line shows it.
void append_escaped(std::string& out, char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x20 && u != 0x7f) {
    out += c;
    return;
  }
  switch (c) {
    case '\n':
      out += "\\n";
      return;
    case '\r':
      out += "\\r";
      return;
    case '\t':
      out += "\\t";
      return;
    default: {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 0xf];
    }
  }
}

// `text` escaped and cut after `limit` characters of the escaped text (never inside an escape or
// a UTF-8 sequence); `cut` says whether it was.
struct Cut {
  std::string text;
  bool cut = false;
};

Cut cut_text(std::string_view text, size_t limit) {
  Cut out;
  for (size_t i = 0; i < text.size(); ++i) {
    const bool continuation = (static_cast<unsigned char>(text[i]) & 0xc0) == 0x80;
    if (out.text.size() >= limit && !continuation) {
      out.cut = true;
      return out;
    }
    append_escaped(out.text, text[i]);
  }
  return out;
}

// "text" or "first characters... (N bytes)".
std::string cut(std::string_view text, size_t limit) {
  Cut c = cut_text(text, limit);
  if (c.cut) c.text += "... (" + std::to_string(text.size()) + " bytes)";
  return c.text;
}

// Above these lengths a field or message must hold a value that no echo() cut.
constexpr size_t kFieldLimit = 120;
constexpr size_t kMessageLimit = 1000;

// "FILE:LINE:COLUMN: error: FIELD: message", the format compilers use, so editors can jump there.
std::string format_error(const std::string& file, SourceLoc loc, const std::string& field,
                         const std::string& message) {
  // A stream rather than operator+: GCC 12 warns falsely (-Wrestrict) on chained appends.
  std::ostringstream text;
  text << escape_control(file);
  if (loc.line > 0) {
    text << ':' << loc.line;
    if (loc.column > 0) text << ':' << loc.column;
  }
  text << ": error: ";
  if (!field.empty()) text << cut(field, kFieldLimit) << ": ";
  text << cut(message, kMessageLimit);
  return text.str();
}

}  // namespace

std::string escape_control(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) append_escaped(out, c);
  return out;
}

std::string echo(std::string_view value, size_t limit) {
  const Cut c = cut_text(value, limit);
  if (!c.cut) return "'" + c.text + "'";
  return "'" + c.text + "...' (" + std::to_string(value.size()) + " bytes)";
}

std::string echo_bare(std::string_view value) {
  return cut(value, kEchoLimit);
}

ModelError::ModelError(std::string file, SourceLoc loc, std::string field, std::string message)
    : std::runtime_error(format_error(file, loc, field, message)),
      file_(std::move(file)),
      loc_(loc),
      field_(std::move(field)),
      message_(std::move(message)) {}

}  // namespace allmin
