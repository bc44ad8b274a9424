#include "allmin/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "allmin/io/input_error.hpp"

namespace allmin {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

void split_csv_line(std::string_view line, std::vector<CsvField>& fields) {
  fields.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::string_view text = trim(raw);
    const size_t lead = text.empty() ? 0 : static_cast<size_t>(text.data() - raw.data());
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"')
      text = trim(text.substr(1, text.size() - 2));
    fields.push_back({text, static_cast<int>(start + lead) + 1});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

CsvReader::CsvReader(std::istream& in, std::string file) : in_(in), file_(std::move(file)) {}

bool CsvReader::next_line() {
  while (std::getline(in_, line_)) {
    ++line_number_;
    if (!line_.empty() && line_.back() == '\r') line_.pop_back();
    if (line_number_ == 1 && line_.starts_with("\xEF\xBB\xBF")) line_.erase(0, 3);  // BOM
    const std::string_view content = trim(line_);
    if (content.empty() || content.front() == '#') continue;
    return true;
  }
  if (in_.bad()) throw InputError(file_, {line_number_, 0}, "", "read error");
  return false;
}

const std::vector<std::string>& CsvReader::read_header(std::string_view expected) {
  if (!next_line()) {
    throw InputError(file_, {}, "", "empty file; expected a header line " + std::string(expected));
  }
  split_csv_line(line_, fields_);
  for (const CsvField& f : fields_) {
    header_.emplace_back(f.text);
    header_columns_.push_back(f.column);
  }
  return header_;
}

bool CsvReader::next_row() {
  if (!next_line()) return false;
  split_csv_line(line_, fields_);
  return true;
}

void CsvReader::require_header_length(std::string_view hint) const {
  const size_t n = fields_.size(), expected = header_.size();
  if (n == expected) return;
  std::string message = "the row has " + std::to_string(n) + (n == 1 ? " field" : " fields") +
                        ", the header has " + std::to_string(expected);
  message += hint;
  // Where the row departs from the header: its end, or its first extra field.
  const int column = n < expected ? static_cast<int>(line_.size()) + 1 : fields_[expected].column;
  throw InputError(file_, {line_number_, column}, "", message);
}

double CsvReader::number(size_t i, const std::string& field) const {
  const std::string_view original = fields_[i].text;
  std::string_view text = original;
  if (text.empty()) fail(i, field, "empty value");
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  std::string quoted;  // appends, not operator+: GCC 12 warns falsely (-Wrestrict) on chains
  quoted.reserve(original.size() + 2);
  quoted += '\'';
  quoted += original;
  quoted += '\'';
  if (ec == std::errc::result_out_of_range)
    fail(i, field, quoted + " is out of the range of a double");
  if (ec != std::errc() || end != text.data() + text.size())
    fail(i, field, quoted + " is not a number");
  if (!std::isfinite(value)) fail(i, field, quoted + " is not a finite number");
  return value;
}

void CsvReader::fail(size_t i, const std::string& field, const std::string& message) const {
  throw InputError(file_, {line_number_, i < fields_.size() ? fields_[i].column : 0}, field,
                   message);
}

void CsvReader::fail_line(const std::string& message) const {
  throw InputError(file_, {line_number_, 0}, "", message);
}

}  // namespace allmin
