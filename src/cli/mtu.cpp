// `allmin mtu --muscle NAME --in states.csv --out forces.csv`: one MTU of the model (Haeufle et
// al. 2014, muscles/mtu.hpp) evaluated on every row of a CSV file of states. The whole input is
// read and checked before anything is written, and a file output appears only complete (it is
// written to a temporary file next to it and renamed), so an error never leaves a partial file.
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "cli/commands.hpp"
#include "model/load_model.hpp"
#include "model/model_error.hpp"
#include "muscles/mtu.hpp"

namespace allmin::cli {
namespace {

namespace fs = std::filesystem;

enum Column { kLce, kLmtu, kDlmtu, kA, kColumns };
constexpr std::array<std::string_view, kColumns> kColumnNames = {"l_CE", "l_MTU", "dl_MTU", "a"};
constexpr std::string_view kExpected = "l_CE, l_MTU, dl_MTU, a";

struct Row {
  std::array<double, kColumns> x{};
};

struct Field {
  std::string_view text;
  int column = 0;  // 1-based character column of the field's first character
};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// Splits a CSV line at commas (no quoting of commas; a field wrapped in double quotes is
// unquoted), trimming blanks around each field.
std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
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
  return fields;
}

std::string in_quotes(std::string_view s) {
  std::string text;  // appends, not operator+: GCC 12 warns falsely (-Wrestrict) on chains
  text.reserve(s.size() + 2);
  text += '\'';
  text += s;
  text += '\'';
  return text;
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& s : items) text += (text.empty() ? "" : ", ") + s;
  return text;
}

// Column order of the header: index[c] is the field position of column c.
std::array<int, kColumns> parse_header(const std::string& file, std::string_view line) {
  if (line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // BOM
  if (trim(line).empty()) {
    throw ModelError(file, {1, 0}, "header",
                     "empty; the first line must name the columns " + std::string(kExpected));
  }
  std::array<int, kColumns> index;
  index.fill(-1);
  std::vector<std::string> extra, missing, duplicate;
  const std::vector<Field> fields = split(line);
  for (int f = 0; f < static_cast<int>(fields.size()); ++f) {
    const Field& field = fields[f];
    if (field.text.empty()) {
      throw ModelError(file, {1, field.column}, "header",
                       "field " + std::to_string(f + 1) + " has no column name (expected " +
                           std::string(kExpected) + ")");
    }
    int c = 0;
    while (c < kColumns && kColumnNames[c] != field.text) ++c;
    if (c == kColumns) {
      extra.push_back(in_quotes(field.text));
    } else if (index[c] >= 0) {
      duplicate.push_back(in_quotes(field.text));
    } else {
      index[c] = f;
    }
  }
  for (int c = 0; c < kColumns; ++c)
    if (index[c] < 0) missing.push_back(in_quotes(kColumnNames[c]));
  if (extra.empty() && missing.empty() && duplicate.empty()) return index;

  std::string message;
  auto add = [&message](const char* what, const std::vector<std::string>& names) {
    if (names.empty()) return;
    message += (message.empty() ? "" : "; ") + std::string(what) +
               (names.size() > 1 ? " columns " : " column ") + join(names);
  };
  add("unexpected", extra);
  add("duplicate", duplicate);
  add("missing", missing);
  if (extra.size() == 1 && missing.size() == 1) {
    message += " (did you mean " + missing[0] + " for " + extra[0] + "?)";
  }
  message += " (the header must name exactly " + std::string(kExpected) + ", in any order)";
  throw ModelError(file, {1, 0}, "header", message);
}

double parse_number(const std::string& file, int line, const Field& field, int column) {
  const std::string name(kColumnNames[column]);
  const std::string where = "column '" + name + "'";
  std::string_view text = field.text;
  if (text.empty()) throw ModelError(file, {line, field.column}, where, "empty value");
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec == std::errc::result_out_of_range) {
    throw ModelError(file, {line, field.column}, where,
                     "value " + in_quotes(field.text) + " is out of the range of a double");
  }
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw ModelError(file, {line, field.column}, where,
                     "value " + in_quotes(field.text) + " is not a number");
  }
  if (!std::isfinite(value)) {
    throw ModelError(file, {line, field.column}, where,
                     "value " + in_quotes(field.text) + " is not a finite number");
  }
  if (column == kA && !(value >= 0 && value <= 1)) {
    throw ModelError(file, {line, field.column}, where,
                     "activity " + in_quotes(field.text) + " is outside [0, 1]");
  }
  if ((column == kLce || column == kLmtu) && value < 0) {
    throw ModelError(file, {line, field.column}, where,
                     "length " + in_quotes(field.text) + " is negative");
  }
  return value;
}

std::vector<Row> read_states(const std::string& file, std::istream& in) {
  std::string line;
  if (!std::getline(in, line)) {
    throw ModelError(file, {}, "",
                     in.bad() ? "cannot read the file"
                              : "empty file; expected a header line naming the columns " +
                                    std::string(kExpected));
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::array<int, kColumns> index = parse_header(file, line);
  const size_t nfield = kColumns;

  std::vector<Row> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty()) continue;  // blank lines (e.g. at the end) carry no row
    const std::vector<Field> fields = split(line);
    if (fields.size() != nfield) {
      throw ModelError(file, {number, 0}, "",
                       "the row has " + std::to_string(fields.size()) + " field" +
                           (fields.size() == 1 ? "" : "s") + ", the header has " +
                           std::to_string(nfield) + " (" + std::string(kExpected) + ")");
    }
    Row row;
    for (int c = 0; c < kColumns; ++c) row.x[c] = parse_number(file, number, fields[index[c]], c);
    rows.push_back(row);
  }
  if (in.bad()) throw ModelError(file, {number, 0}, "", "read error");
  return rows;
}

std::string_view branch_name(MtuBranch branch) {
  switch (branch) {
    case MtuBranch::concentric:
      return "concentric";
    case MtuBranch::eccentric:
      return "eccentric";
    case MtuBranch::no_real_root:
      return "no_real_root";
  }
  return "unknown";
}

void append_number(std::string& out, double value) {
  char buffer[40];
  const int n = std::snprintf(buffer, sizeof buffer, "%.17g", value);
  out.append(buffer, static_cast<size_t>(n));
}

std::string evaluate(const MtuConstants& c, const std::vector<Row>& rows) {
  std::string out = "l_CE,l_MTU,dl_MTU,a,F_MTU,dl_CE,F_SEE,F_PEE,F_isom,F_CE,F_SDE,branch\n";
  out.reserve(out.size() + rows.size() * 220);
  for (const Row& row : rows) {
    const MtuForces f = evaluate_mtu(c, row.x[kLce], row.x[kLmtu], row.x[kDlmtu], row.x[kA]);
    for (double v : row.x) {
      append_number(out, v);
      out += ',';
    }
    for (double v : {f.F_MTU, f.dl_CE, f.F_SEE, f.F_PEE, f.F_isom, f.F_CE, f.F_SDE}) {
      append_number(out, v);
      out += ',';
    }
    out += branch_name(f.branch);
    out += '\n';
  }
  return out;
}

std::string error_text(int error) {
  return std::strerror(error);
}

// Writes `text` to `file` all at once: a temporary file in the same folder, renamed over it.
void write_atomically(const std::string& file, const std::string& text) {
  const fs::path target(file);
  std::string tmp_name = ".";
  tmp_name += target.filename().string();
  tmp_name += ".tmp-";
  tmp_name += std::to_string(static_cast<long>(::getpid()));
  const fs::path tmp = target.parent_path() / tmp_name;
  errno = 0;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw ModelError(file, {}, "",
                       "cannot create the output file" + (errno ? ": " + error_text(errno) : ""));
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      const int error = errno;
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw ModelError(file, {}, "",
                       "cannot write the output file" + (error ? ": " + error_text(error) : ""));
    }
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw ModelError(file, {}, "", "cannot write the output file: " + ec.message());
  }
}

}  // namespace

int run_mtu(const MtuOptions& options) {
  const std::string model_file = options.model.empty() ? bundled_model_path() : options.model;
  const Model model = load_model(model_file);
  const int m = model.muscle_id(options.muscle);
  if (m < 0) {
    throw ModelError(model.source_file, {}, "--muscle",
                     "no MTU named " + in_quotes(options.muscle) + " in model '" + model.name +
                         "'" + name_hint(options.muscle, model.muscle_names));
  }

  const bool to_stdout = options.out == "-";
  if (!to_stdout) {
    std::error_code ec;
    if (options.out.empty()) throw std::runtime_error("--out: empty file name");
    if (fs::is_directory(options.out, ec)) {
      throw ModelError(options.out, {}, "", "is a directory, not an output file");
    }
  }

  std::vector<Row> rows;
  if (options.in == "-") {
    rows = read_states("<stdin>", std::cin);
  } else {
    std::error_code ec;
    if (fs::is_directory(options.in, ec)) {
      throw ModelError(options.in, {}, "", "is a directory, not a CSV file");
    }
    errno = 0;
    std::ifstream in(options.in, std::ios::binary);
    if (!in) {
      const int error = errno;
      throw ModelError(options.in, {}, "",
                       "cannot open the input file" + (error ? ": " + error_text(error) : ""));
    }
    rows = read_states(options.in, in);
  }

  const std::string text = evaluate(model.muscle_constants[m], rows);
  if (to_stdout) {
    std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("cannot write to standard output");
  } else {
    write_atomically(options.out, text);
  }
  return 0;
}

}  // namespace allmin::cli
