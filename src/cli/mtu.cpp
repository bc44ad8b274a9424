// `allmin mtu --muscle NAME --in states.csv --out forces.csv`: one MTU of the model (Haeufle et
// al. 2014, muscles/mtu.hpp) evaluated on every row of a CSV file of states. The whole input is
// read and checked before anything is written, and a file output appears only complete (an
// OutputFile: a temporary file next to it, renamed; every write checked), so an error never
// leaves a partial file.
#include <array>
#include <cerrno>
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

#include "allmin/io/csv.hpp"
#include "allmin/io/input_error.hpp"
#include "allmin/io/output_file.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/muscles/mtu.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {
namespace {

namespace fs = std::filesystem;

enum Column { kLce, kLmtu, kDlmtu, kA, kColumns };
constexpr std::array<std::string_view, kColumns> kColumnNames = {"l_CE", "l_MTU", "dl_MTU", "a"};
constexpr std::string_view kExpected = "l_CE, l_MTU, dl_MTU, a";

struct Row {
  std::array<double, kColumns> x{};
};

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
std::array<int, kColumns> parse_header(const std::string& file, CsvReader& csv) {
  const std::vector<std::string>& header =
      csv.read_header("naming the columns " + std::string(kExpected));
  std::array<int, kColumns> index;
  index.fill(-1);
  std::vector<std::string> extra, missing, duplicate;
  for (int f = 0; f < static_cast<int>(header.size()); ++f) {
    const std::string& name = header[f];
    if (name.empty()) {
      csv.fail(f, "header",
               "field " + std::to_string(f + 1) + " has no column name (expected " +
                   std::string(kExpected) + ")");
    }
    int c = 0;
    while (c < kColumns && kColumnNames[c] != name) ++c;
    if (c == kColumns) {
      extra.push_back(in_quotes(name));
    } else if (index[c] >= 0) {
      duplicate.push_back(in_quotes(name));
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
  throw InputError(file, {csv.line(), 0}, "header", message);
}

// Field `field` of the current row as column `column`'s value, checked against its range.
double parse_number(const CsvReader& csv, size_t field, int column) {
  const std::string where = "column '" + std::string(kColumnNames[column]) + "'";
  const double value = csv.number(field, where);
  const std::string text = in_quotes(csv.fields()[field].text);
  if (column == kA && !(value >= 0 && value <= 1))
    csv.fail(field, where, "activity " + text + " is outside [0, 1]");
  if ((column == kLce || column == kLmtu) && value < 0)
    csv.fail(field, where, "length " + text + " is negative");
  return value;
}

std::vector<Row> read_states(const std::string& file, std::istream& in) {
  CsvReader csv(in, file);
  const std::array<int, kColumns> index = parse_header(file, csv);
  std::vector<Row> rows;
  while (csv.next_row()) {
    csv.require_header_length(" (" + std::string(kExpected) + ")");
    Row row;
    for (int c = 0; c < kColumns; ++c) row.x[c] = parse_number(csv, index[c], c);
    rows.push_back(row);
  }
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

}  // namespace

int run_mtu(const MtuOptions& options) {
  const std::string model_file = options.model.empty() ? bundled_model_path() : options.model;
  const Model model = load_model(model_file);
  const int m = model.muscle_id(options.muscle);
  if (m < 0) {
    throw InputError(model.source_file, {}, "--muscle",
                     "no MTU named " + in_quotes(options.muscle) + " in model '" + model.name +
                         "'" + name_hint(options.muscle, model.muscle_names));
  }

  const bool to_stdout = options.out == "-";
  if (!to_stdout) {
    std::error_code ec;
    if (options.out.empty()) throw std::runtime_error("--out: empty file name");
    if (fs::is_directory(options.out, ec)) {
      throw InputError(options.out, {}, "", "is a directory, not an output file");
    }
  }

  std::vector<Row> rows;
  if (options.in == "-") {
    rows = read_states("<stdin>", std::cin);
  } else {
    std::error_code ec;
    if (fs::is_directory(options.in, ec)) {
      throw InputError(options.in, {}, "", "is a directory, not a CSV file");
    }
    errno = 0;
    std::ifstream in(options.in, std::ios::binary);
    if (!in) {
      const int error = errno;
      throw InputError(options.in, {}, "",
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
    write_file(options.out, text);  // io/output_file.hpp: all at once, checked
  }
  return 0;
}

}  // namespace allmin::cli
