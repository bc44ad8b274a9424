// Writes a run's results folder (scenario/run.hpp lists the files) and fills the in-memory
// RunTable: a header per table at the start, one row per output time, and at the end the
// files that need the whole run (states.sto, which states its row count first, summary.json,
// scene.json). Rows are formatted into reused buffers: no allocation per row once the
// buffers have grown to a row's length.
// Every file is an OutputFile (io/output_file.hpp): written at a temporary name and renamed
// when complete, every write checked (OutputError naming the file). The constructor removes
// an earlier run's files from the folder (summary.json first) and finish() writes summary.json
// last, so a folder with a summary.json holds a run that ended (complete or stopped with its
// reason) and a run that is killed leaves no summary.json. Without finish() (an exception),
// the temporary files are removed.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "allmin/io/output_file.hpp"

#include "allmin/scenario/recorder.hpp"
#include "allmin/scenario/results_schema.hpp"
#include "allmin/scenario/run.hpp"

namespace allmin {

class ResultsWriter {
 public:
  // With a non-empty `out_dir`, creates the folder, removes an earlier run's files and opens
  // results.csv (and paths.csv with `paths`) at temporary names; throws std::runtime_error
  // (OutputError) when it cannot.
  ResultsWriter(const std::string& out_dir, bool paths);

  // Headers, and room for `rows` rows in the table and the OpenSim states.
  void begin(const Model& model, const ResultsSchema& schema, RunTable* table, long rows);
  void write(const Recorder& recorder);
  // Completes results.csv and paths.csv, writes states.sto, scene.json and, last,
  // summary.json (nothing without a folder). Throws OutputError.
  void finish(const Model& model, const Scenario& scenario, const RunSummary& summary);

 private:
  void keep_states(const std::vector<double>& row);

  std::filesystem::path dir_;
  bool files_ = false, paths_ = false;
  std::optional<OutputFile> csv_, paths_csv_;  // at temporary names until finish()
  RunTable* table_ = nullptr;
  std::string line_;  // one formatted row, reused
  // The OpenSim states: which results columns, and their rows (written at the end, when the
  // row count is known).
  std::vector<int> sto_columns_;
  std::vector<double> sto_rows_;
};

// summary.json's content, as text (also for the Python binding).
std::string summary_json(const Scenario& scenario, const RunSummary& summary);

}  // namespace allmin
