// The one CSV reader of allmin's inputs (a scenario's stimulation file, a results folder's
// results.csv, `allmin mtu --in`), with one set of rules:
//   - a UTF-8 byte order mark before the first line is ignored; lines end in \n or \r\n;
//   - blank lines and lines starting with '#' carry no row;
//   - the first other line is the header;
//   - fields are split at every comma (no quoted commas), blanks (spaces, tabs) around a field
//     are trimmed and a field wrapped in double quotes is unquoted;
//   - a number is a finite decimal (std::from_chars, a leading '+' allowed).
// Every problem is an InputError naming the file, the line, the field's character column and
// the caller's name for the field.
#pragma once

#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace allmin {

// `s` without leading and trailing spaces and tabs.
std::string_view trim(std::string_view s);

struct CsvField {
  std::string_view text;  // trimmed and unquoted; valid until the next line is read
  int column = 0;         // 1-based character column of its first character
};

// The fields of one line (see the rules above), into `fields` (cleared first).
void split_csv_line(std::string_view line, std::vector<CsvField>& fields);

class CsvReader {
 public:
  // `file` names the input in messages ("<stdin>" for a stream).
  CsvReader(std::istream& in, std::string file);

  const std::string& file() const { return file_; }

  // The header's names: the first line with content; an InputError for an empty input
  // ("empty file; expected a header line <expected>").
  const std::vector<std::string>& read_header(std::string_view expected);
  const std::vector<std::string>& header() const { return header_; }
  int header_column(size_t i) const { return header_columns_[i]; }  // 1-based

  // The next row (the fields of the next line with content); false at the end of the input.
  bool next_row();
  const std::vector<CsvField>& fields() const { return fields_; }
  int line() const { return line_number_; }  // the current line's 1-based number

  // The current row must have as many fields as the header; `hint` is added to the message.
  void require_header_length(std::string_view hint = {}) const;
  // Field i of the current row as a finite number; `field` names it in messages.
  double number(size_t i, const std::string& field) const;
  // An InputError at the current line and field i's column (0: the whole line).
  [[noreturn]] void fail(size_t i, const std::string& field, const std::string& message) const;
  [[noreturn]] void fail_line(const std::string& message) const;

 private:
  bool next_line();  // the next line with content into line_; false at the end

  std::istream& in_;
  std::string file_;
  std::string line_;
  int line_number_ = 0;
  std::vector<CsvField> fields_;
  std::vector<std::string> header_;
  std::vector<int> header_columns_;
};

}  // namespace allmin
