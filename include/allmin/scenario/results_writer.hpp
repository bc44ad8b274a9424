// Writes a run's results folder (scenario/run.hpp lists the files) and fills the in-memory
// RunTable: a header per table at the start, one row per output time, and at the end the
// files that need the whole run (states.sto, which states its row count first, summary.json,
// scene.json). Rows are formatted into reused buffers: no allocation per row once the
// buffers have grown to a row's length.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "allmin/scenario/recorder.hpp"
#include "allmin/scenario/results_schema.hpp"
#include "allmin/scenario/run.hpp"

namespace allmin {

class ResultsWriter {
 public:
  // With a non-empty `out_dir`, creates the folder and opens results.csv (and paths.csv with
  // `paths`); throws std::runtime_error when it cannot.
  ResultsWriter(const std::string& out_dir, bool paths);

  // Headers, and room for `rows` rows in the table and the OpenSim states.
  void begin(const Model& model, const ResultsSchema& schema, RunTable* table, long rows);
  void write(const Recorder& recorder);
  // states.sto, summary.json and scene.json (nothing without a folder).
  void finish(const Model& model, const Scenario& scenario, const RunSummary& summary);

 private:
  void keep_states(const std::vector<double>& row);

  std::filesystem::path dir_;
  bool files_ = false, paths_ = false;
  std::ofstream csv_, paths_csv_;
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
