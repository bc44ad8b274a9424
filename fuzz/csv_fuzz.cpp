// Fuzz target `csv`: the CSV readers of allmin's inputs (io/csv.hpp). The input's first byte
// picks the reader, the rest is the file:
//   'r'  results.csv of a results folder (read_results_csv, `allmin view`);
//   'm'  the states of `allmin mtu --in` (run_mtu on the small test model's flexor, which
//        then evaluates the MTU on every row and writes its output file);
//   's'  a scenario's stimulation.file (read_stimulation against the bundled model, loaded
//        once);
//   else the reader itself: the header, then every field of every row as a number.
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "allmin/io/csv.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/model_file/yaml_reader.hpp"
#include "allmin/scenario/sections.hpp"
#include "cli/commands.hpp"
#include "fuzz_support.hpp"
#include "viewer/results_folder.hpp"

#ifndef ALLMIN_FUZZ_TEST_MODEL
#error "ALLMIN_FUZZ_TEST_MODEL: the small test model (fuzz/CMakeLists.txt)"
#endif

namespace {

namespace fs = std::filesystem;

void read_generic(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  allmin::CsvReader csv(in, file.string());
  const std::vector<std::string>& header = csv.read_header("(any)");
  while (csv.next_row()) {
    csv.require_header_length();
    for (size_t i = 0; i < header.size(); ++i) csv.number(i, header[i]);
  }
}

void read_mtu_states(const fs::path& dir, const fs::path& file) {
  allmin::cli::MtuOptions options;
  options.model = ALLMIN_FUZZ_TEST_MODEL;
  options.muscle = "flexor";
  options.in = file.string();
  options.out = (dir / "forces.csv").string();
  allmin::cli::run_mtu(options);
  // Rows that pass the reader's checks (finite, lengths >= 0, a in [0, 1]) must give finite
  // forces: a nan or inf in the output is an input accepted wrongly.
  std::ifstream out(options.out, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(out)), std::istreambuf_iterator<char>());
  if (text.find("nan") != std::string::npos || text.find("inf") != std::string::npos) {
    std::fprintf(stderr, "fuzz csv: allmin mtu accepted states that give a non-finite output\n");
    std::abort();
  }
}

void read_stimulation_file(const fs::path& dir, const fs::path& file) {
  static const allmin::Model model = allmin::load_model(allmin::bundled_model_path());
  // The section as a scenario beside the file would hold it: {file: stimulation.csv}.
  const allmin::yaml::Reader reader((dir / "scenario.yaml").string());
  YAML::Node node;
  node["file"] = file.filename().string();
  allmin::read_stimulation(reader, node, model);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fuzz = allmin::fuzz;
  if (size == 0) return 0;
  const char kind = static_cast<char>(data[0]);
  const fs::path dir = fuzz::fresh_scratch_dir();
  const fs::path file = dir / "input.csv";
  fuzz::write_file(file, fuzz::as_text(data + 1, size - 1));
  fuzz::expect_clean_error([&] {
    switch (kind) {
      case 'r':
        allmin::read_results_csv(file.string());
        break;
      case 'm':
        read_mtu_states(dir, file);
        break;
      case 's':
        read_stimulation_file(dir, file);
        break;
      default:
        read_generic(file);
    }
  });
  return 0;
}
