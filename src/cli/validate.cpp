// `allmin validate [MODEL] [--json] [-o DIR]`: the model against published human data
// (validation/validation.hpp). One row per check; exit status 1 when any check fails. With -o,
// DIR/validation.json (checks and curves) and one PNG per joint, drawn by the Python module
// allmin.validation_plots with the interpreter found at configure time.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "allmin/io/output_file.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/validation/report_json.hpp"
#include "allmin/validation/validation.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {
namespace {

using validation::Check;
using validation::CheckStatus;

// "Anderson DE, ... (2007) Title" -> "Anderson 2007": the table keeps to one line per check.
std::string short_source(const std::string& source) {
  const std::size_t open = source.find('(');
  const std::size_t close = source.find(')', open);
  if (open == std::string::npos || close != open + 5) return source.substr(0, source.find(';'));
  // The first author's surname: the words before the first comma, less the initials.
  std::string author = source.substr(0, std::min(source.find(','), open));
  while (!author.empty() && author.back() == ' ') author.pop_back();
  const std::size_t last = author.rfind(' ');
  if (last != std::string::npos && std::all_of(author.begin() + last + 1, author.end(),
                                               [](char ch) { return std::isupper(ch); }))
    author.erase(last);
  return author + " " + source.substr(open + 1, 4);
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

int digits_for(const Check& c) {
  return c.unit == "N m" ? 1 : c.unit == "cm" ? 2 : 3;
}

std::string band_text(const Check& c) {
  const int k = digits_for(c);
  if (!std::isfinite(c.band_high)) return ">= " + fixed(c.band_low, k);
  if (c.band_low == 0) return "<= " + fixed(c.band_high, k);
  return fixed(c.band_low, k) + "-" + fixed(c.band_high, k);
}

void print_table(const validation::Report& report, const std::string& model_file) {
  std::printf("allmin validate: %s\n\n", model_file.c_str());
  std::printf("%-46s %10s %-12s %16s %-16s %s\n", "check", "model", "unit", "reference", "band",
              "result  source");
  int passed = 0, failed = 0, skipped = 0;
  for (const Check& c : report.checks) {
    const int k = digits_for(c);
    std::string reference = fixed(c.reference, k);
    if (std::isfinite(c.reference) && c.reference_sd > 0)
      reference += " +/- " + fixed(c.reference_sd, k);
    std::printf(
        "%-46s %10s %-12s %16s %-16s %-7s %s\n", c.name.c_str(), fixed(c.value, k).c_str(),
        c.unit.c_str(), reference.c_str(),
        c.status == CheckStatus::skipped ? "-" : band_text(c).c_str(),
        c.status == CheckStatus::fail ? "FAIL"
                                      : std::string(validation::to_string(c.status)).c_str(),
        c.status == CheckStatus::skipped ? c.detail.c_str() : short_source(c.source).c_str());
    (c.status == CheckStatus::pass ? passed : c.status == CheckStatus::fail ? failed : skipped)++;
  }
  std::printf("\n%d checks: %d passed, %d failed, %d skipped (details: --json; figures: -o DIR)\n",
              static_cast<int>(report.checks.size()), passed, failed, skipped);
}

// Runs ALLMIN_PYTHON_EXECUTABLE -m allmin.validation_plots JSON -o DIR and waits for it.
void draw_figures(const std::filesystem::path& json_file, const std::filesystem::path& dir) {
#if defined(ALLMIN_PYTHON_EXECUTABLE) && defined(ALLMIN_PYTHON_DIR)
  const std::string python = ALLMIN_PYTHON_EXECUTABLE;
  std::string path = ALLMIN_PYTHON_DIR;
  if (const char* old = std::getenv("PYTHONPATH"); old != nullptr && *old != '\0')
    path += std::string(":") + old;
  std::vector<std::string> words = {
      python, "-m", "allmin.validation_plots", json_file.string(), "-o", dir.string()};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = ::fork();
  if (pid < 0)
    throw std::runtime_error(std::string("validate: cannot fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::setenv("PYTHONPATH", path.c_str(), 1);
    ::execv(python.c_str(), argv.data());
    std::fprintf(stderr, "allmin: error: validate: cannot run %s: %s\n", python.c_str(),
                 std::strerror(errno));
    std::_Exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("validate: drawing the figures failed (" + json_file.string() +
                             " was written)");
#else
  (void)json_file;
  (void)dir;
  throw std::runtime_error(
      "validate: -o needs the Python module for its figures (configured with -DALLMIN_PYTHON=OFF)");
#endif
}

}  // namespace

int run_validate(const ValidateOptions& options) {
  const std::string file = options.model.empty() ? bundled_model_path() : options.model;
  const Model model = load_model(file);
  const bool figures = !options.out.empty();
  const validation::Report report = validation::validate(model, figures);

  if (options.json) {
    std::cout << validation::report_json(report, file, false).dump(2) << '\n';
  } else {
    print_table(report, file);
  }
  if (figures) {
    const std::filesystem::path dir(options.out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw std::runtime_error("validate: cannot create " + dir.string() + ": " + ec.message());
    const std::filesystem::path json_file = dir / "validation.json";
    write_file(json_file.string(), validation::report_json(report, file, true).dump(1) + "\n");
    draw_figures(json_file, dir);
  }
  return report.passed() ? 0 : 1;
}

}  // namespace allmin::cli
