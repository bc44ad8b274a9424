// Determinism: the same scenario gives byte-identical results files whether it runs alone, in
// several threads of one process at once, or as another `allmin simulate` process. A run
// keeps all its mutable state in its own Simulation (Data, integrator memory, controllers), so
// any difference would expose shared mutable state or uninitialised memory.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"

namespace allmin {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  EXPECT_TRUE(in) << file;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// summary.json less the lines that time the machine (wall_time, real_time_factor) and name the
// results' folder or model path: the rest (steps, peaks, warnings) must match exactly.
std::string summary_without_timing(const fs::path& dir) {
  std::istringstream in(read_bytes(dir / "summary.json"));
  std::string line, kept;
  while (std::getline(in, line)) {
    if (line.find("\"wall_time\"") != std::string::npos ||
        line.find("\"real_time_factor\"") != std::string::npos)
      continue;
    kept += line + '\n';
  }
  return kept;
}

void expect_same_results(const fs::path& reference, const fs::path& other) {
  for (const char* name : {"results.csv", "paths.csv", "states.sto", "scene.json"}) {
    if (!fs::exists(reference / name)) continue;
    EXPECT_EQ(read_bytes(reference / name), read_bytes(other / name))
        << name << " differs between " << reference << " and " << other;
  }
  EXPECT_EQ(summary_without_timing(reference), summary_without_timing(other)) << other;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("allmin_determinism_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

// Scenarios that between them exercise contacts with friction switches, belts with a
// retractor lock, the settled start, delayed λ-controllers and path output.
class Determinism : public ::testing::TestWithParam<const char*> {};

TEST_P(Determinism, ThreadsAndProcessesGiveByteIdenticalResults) {
  const std::string name = GetParam();
  const std::string file = std::string(ALLMIN_SCENARIO_DIR) + "/" + name + ".yaml";
  const LoadedScenario loaded = load_scenario(file);

  const fs::path alone = fresh_dir(name + "_alone");
  ASSERT_TRUE(run_scenario(loaded.model, loaded.scenario, alone.string()).complete);

  // Three runs at once, sharing the immutable Model and Scenario as a batch of runs would.
  constexpr int kThreads = 3;
  std::vector<fs::path> dirs;
  std::vector<int> complete(kThreads, 0);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    dirs.push_back(fresh_dir(name + "_thread" + std::to_string(i)));
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      complete[i] = run_scenario(loaded.model, loaded.scenario, dirs[i].string()).complete;
    });
  }
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < kThreads; ++i) {
    ASSERT_TRUE(complete[i]) << "thread " << i;
    expect_same_results(alone, dirs[i]);
  }

  // The command line, in a process of its own.
  const fs::path process = fresh_dir(name + "_process");
  const std::string command = std::string(ALLMIN_CLI) + " simulate '" + file + "' -o '" +
                              process.string() + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  expect_same_results(alone, process);

  fs::remove_all(alone);
  fs::remove_all(process);
  for (const fs::path& dir : dirs) fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Determinism,
                         ::testing::Values("braking", "forearm-lambda-hold", "relaxed-sitting"),
                         [](const auto& param_info) {
                           std::string id = param_info.param;
                           for (char& c : id)
                             if (c == '-') c = '_';
                           return id;
                         });

}  // namespace
}  // namespace allmin
