// The accuracy-cost curve of the integrators (issue 8, part 3): for each scenario, the maximum
// joint-angle error of runs at a range of integrators and tolerances against a tight-tolerance
// reference run, versus their wall and CPU time. Writes accuracy_cost.csv and accuracy_cost.md (and
// with --plot accuracy_cost.png through Debian's matplotlib) into --out. See bench/README.md.
//
// The reference is CVODE BDF at rtol = atol = 1e-10 (--reference; --reference-for sets another
// per scenario). Until the friction switches were located events (2026-12-17) CVODE crawled
// through braking at 1e-9 or tighter, and braking's references were fixed-step RK4 at 1e-6 s.
// Each reference's own error is estimated by a "reference check" row (the same method one
// notch coarser). References are cached in --cache, keyed by a hash of the equations' version,
// the scenario's and its model's file text and the reference settings; missing ones run in
// parallel threads (one per core) before any timed candidate; the candidates run one at a time.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "allmin/scenario/run.hpp"
#include "allmin/scenario/scenario.hpp"

namespace fs = std::filesystem;

namespace allmin {
namespace {

using Clock = std::chrono::steady_clock;

// Part of the reference cache key: change it whenever the model's equations change (the files'
// text alone then leaves stale references). 2026-12-17: stick-slip friction with hysteresis.
constexpr const char* kEquationsVersion = "friction modes with hysteresis (2026-12-17)";

// This process's CPU time [s]: with one thread running, the time the run would take on an idle
// core (the machine is shared; wall time includes waiting for the CPU).
double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string read_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// FNV-1a, 64 bit: a hash that is the same for every build (unlike std::hash).
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// The joint angles (result columns q/<dof> of the model's joint DoFs) at every output row.
struct Angles {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
};

Angles run_angles(const LoadedScenario& loaded, const IntegratorSettings& settings,
                  RunSummary& summary, const std::function<void(Simulation&)>& prepare = {}) {
  Scenario s = loaded.scenario;
  s.integrator = settings;
  RunTable table;
  summary = run_scenario(loaded.model, s, "", nullptr, &table, prepare);
  Angles out;
  std::vector<size_t> columns;
  for (int dof = loaded.model.root_nv(); dof < loaded.model.nv; ++dof) {
    const std::string name = "q/" + loaded.model.dof_names[dof];
    const auto it = std::find(table.columns.begin(), table.columns.end(), name);
    if (it == table.columns.end()) continue;
    columns.push_back(static_cast<size_t>(it - table.columns.begin()));
    out.names.push_back(loaded.model.dof_names[dof]);
  }
  const size_t width = table.columns.size();
  for (size_t row = 0; width > 0 && (row + 1) * width <= table.values.size(); ++row) {
    std::vector<double> q;
    for (size_t c : columns) q.push_back(table.values[row * width + c]);
    out.rows.push_back(std::move(q));
  }
  return out;
}

struct Reference {
  Angles angles;
  long steps = 0, rhs = 0;
  double wall = 0;
  bool cached = false;
};

constexpr char kMagic[] = "allmin-accuracy-reference/1";

bool read_reference(const std::string& file, Reference& ref) {
  std::ifstream in(file);
  std::string magic;
  size_t rows = 0, cols = 0;
  if (!std::getline(in, magic) || magic != kMagic) return false;
  if (!(in >> rows >> cols >> ref.steps >> ref.rhs >> ref.wall)) return false;
  ref.angles.names.resize(cols);
  for (std::string& n : ref.angles.names) in >> n;
  ref.angles.rows.assign(rows, std::vector<double>(cols));
  for (auto& row : ref.angles.rows) {
    for (double& v : row) {
      if (!(in >> v)) return false;
    }
  }
  ref.cached = true;
  return true;
}

void write_reference(const std::string& file, const Reference& ref) {
  const std::string tmp = file + ".tmp";
  {
    std::ofstream out(tmp);
    out.precision(17);
    out << kMagic << "\n"
        << ref.angles.rows.size() << " " << ref.angles.names.size() << " " << ref.steps << " "
        << ref.rhs << " " << ref.wall << "\n";
    for (const std::string& n : ref.angles.names) out << n << "\n";
    for (const auto& row : ref.angles.rows) {
      for (size_t i = 0; i < row.size(); ++i) out << (i ? " " : "") << row[i];
      out << "\n";
    }
  }
  fs::rename(tmp, file);
}

struct Candidate {
  std::string integrator;  // cvode_bdf, cvode_bdf2 (max_order 2), arkode_erk, fixed_step
  IntegratorSettings settings;
  bool is_default = false;  // the scenario's own setting
};

std::string describe(const Candidate& c) {
  const IntegratorSettings& s = c.settings;
  if (s.kind == IntegratorKind::fixed_step) return "fixed_step h " + format("%.0e", s.fixed_step);
  std::string out = std::string(to_string(s.kind));
  if (s.kind == IntegratorKind::cvode_bdf) {
    out += s.max_order == 0 ? " order<=5" : " order<=" + std::to_string(s.max_order);
  }
  return out + " rtol " + format("%.0e", s.rtol) + " atol " + format("%.0e", s.atol);
}

// "cvode:1e-10" (CVODE BDF at rtol = atol = 1e-10) or "rk4:1e-6" (fixed-step RK4, h = 1e-6 s).
IntegratorSettings parse_reference(const std::string& spec) {
  IntegratorSettings s;
  s.max_steps = 100000000;
  const size_t colon = spec.find(':');
  const std::string kind = colon == std::string::npos ? "cvode" : spec.substr(0, colon);
  const double value = std::stod(colon == std::string::npos ? spec : spec.substr(colon + 1));
  if (kind == "cvode") {
    s.rtol = s.atol = value;
  } else if (kind == "rk4") {
    s.kind = IntegratorKind::fixed_step;
    s.fixed_step = value;
  } else {
    throw std::invalid_argument("reference '" + spec + "': use cvode:TOL or rk4:STEP");
  }
  return s;
}

std::string describe_reference(const IntegratorSettings& s) {
  if (s.kind == IntegratorKind::fixed_step)
    return "fixed-step RK4, h = " + format("%.0e", s.fixed_step) + " s";
  return "CVODE BDF at rtol = atol = " + format("%.0e", s.rtol);
}

struct Result {
  Candidate candidate;
  bool complete = false;
  std::string error;
  double max_error = NAN;
  std::string worst_joint;
  double worst_time = 0;
  std::vector<double> walls, cpus;
  double wall = 0, cpu = 0;  // medians
  long steps = 0, rhs = 0;
  double simulated = 0;
  bool pareto = false;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? NAN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The own setting rerun with its tolerances multiplied by 1 + k 1e-8 (k = 0 .. K-1): how much
// of a difference between single runs is luck. CVODE's discrete decisions (step-size changes,
// Jacobian and matrix updates, order) turn rounding-level differences into different step
// sequences.
struct Spread {
  std::vector<double> factors, steps, rhs, errors, cpus;  // complete runs only
};

struct ScenarioRun {
  std::string name, file;
  IntegratorSettings reference_settings;
  LoadedScenario loaded;
  Reference reference;
  std::string cache_file;
  std::vector<Result> results;
  Spread spread;
};

std::vector<Candidate> candidates(const Scenario& s, const IntegratorSettings& reference,
                                  const std::vector<double>& rtols,
                                  const std::vector<double>& steps, double atol_ratio,
                                  long max_steps) {
  std::vector<Candidate> out;
  Candidate own{"scenario", s.integrator, true};
  out.push_back(own);
  // The reference's own error, estimated by the same method one notch coarser: RK4 at twice the
  // step (first order at the contact and friction switches, so the difference is about the
  // error of the finer run), CVODE at 10 times the tolerance.
  Candidate check{"reference-check", reference, false};
  if (reference.kind == IntegratorKind::fixed_step) {
    check.settings.fixed_step *= 2;
  } else {
    check.settings.rtol *= 10;
    check.settings.atol *= 10;
  }
  out.push_back(check);
  const auto add = [&](const std::string& integrator, IntegratorKind kind, int order, double rtol) {
    Candidate c{integrator, IntegratorSettings{}, false};
    c.settings.kind = kind;
    c.settings.max_order = order;
    c.settings.rtol = rtol;
    // Rounded to 6 digits: atol as the scenario files write it (1e-5 * 0.01 is not the double
    // nearest 1e-7, and a 1-ulp change in atol changes braking's step sequence, 3098 against
    // 3301 steps).
    c.settings.atol = std::stod(format("%.6g", rtol * atol_ratio));
    c.settings.max_steps = max_steps;
    out.push_back(c);
  };
  for (double rtol : rtols) add("cvode_bdf", IntegratorKind::cvode_bdf, 0, rtol);
  for (double rtol : rtols) add("cvode_bdf2", IntegratorKind::cvode_bdf, 2, rtol);
  for (double rtol : rtols) add("arkode_erk", IntegratorKind::arkode_erk, 0, rtol);
  for (double h : steps) {
    Candidate c{"fixed_step", IntegratorSettings{}, false};
    c.settings.kind = IntegratorKind::fixed_step;
    c.settings.fixed_step = h;
    c.settings.max_steps = max_steps;
    out.push_back(c);
  }
  return out;
}

void compare(const Angles& run, const Reference& ref, double output_rate, Result& r) {
  if (run.rows.size() != ref.angles.rows.size() || run.names != ref.angles.names) {
    r.max_error = NAN;
    return;
  }
  r.max_error = 0;
  for (size_t k = 0; k < run.rows.size(); ++k) {
    for (size_t j = 0; j < run.rows[k].size(); ++j) {
      const double e = std::abs(run.rows[k][j] - ref.angles.rows[k][j]);
      if (!(e <= r.max_error)) {  // also catches NaN
        r.max_error = std::isnan(e) ? INFINITY : e;
        r.worst_joint = run.names[j];
        r.worst_time = static_cast<double>(k) / output_rate;
      }
    }
  }
}

void mark_pareto(std::vector<Result>& results) {
  for (Result& a : results) {
    a.pareto = a.complete && std::isfinite(a.max_error);
    for (const Result& b : results) {
      if (&a == &b || !b.complete || !std::isfinite(b.max_error)) continue;
      if (b.cpu <= a.cpu && b.max_error <= a.max_error &&
          (b.cpu < a.cpu || b.max_error < a.max_error)) {
        a.pareto = false;
        break;
      }
    }
  }
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_csv(const std::string& file, const std::vector<ScenarioRun>& runs) {
  std::ofstream out(file);
  out.precision(6);
  out << "scenario,integrator,kind,max_order,rtol,atol,fixed_step,setting,is_default,complete,"
         "max_error_rad,worst_joint,worst_time_s,wall_s,wall_min_s,repetitions,steps,rhs,"
         "real_time_factor,cpu_s,cpu_vs_default,pareto,error\n";
  for (const ScenarioRun& sr : runs) {
    double default_cpu = NAN;
    for (const Result& r : sr.results)
      if (r.candidate.is_default) default_cpu = r.cpu;
    for (const Result& r : sr.results) {
      const IntegratorSettings& s = r.candidate.settings;
      const bool fixed = s.kind == IntegratorKind::fixed_step;
      out << sr.name << "," << r.candidate.integrator << "," << to_string(s.kind) << ","
          << s.max_order << "," << (fixed ? NAN : s.rtol) << "," << (fixed ? NAN : s.atol) << ","
          << (fixed ? s.fixed_step : NAN) << "," << csv_field(describe(r.candidate)) << ","
          << (r.candidate.is_default ? 1 : 0) << "," << (r.complete ? 1 : 0) << "," << r.max_error
          << "," << r.worst_joint << "," << r.worst_time << "," << r.wall << ","
          << *std::min_element(r.walls.begin(), r.walls.end()) << "," << r.walls.size() << ","
          << r.steps << "," << r.rhs << "," << (r.wall > 0 ? r.simulated / r.wall : 0) << ","
          << r.cpu << "," << r.cpu / default_cpu << "," << (r.pareto ? 1 : 0) << ","
          << csv_field(r.error) << "\n";
    }
  }
}

void write_spread_csv(const std::string& file, const std::vector<ScenarioRun>& runs) {
  std::ofstream out(file);
  out.precision(10);
  out << "scenario,tolerance_factor,steps,rhs,max_error_rad,cpu_ms\n";
  for (const ScenarioRun& sr : runs) {
    const Spread& sp = sr.spread;
    for (size_t k = 0; k < sp.steps.size(); ++k) {
      out << sr.name << "," << sp.factors[k] << "," << sp.steps[k] << "," << sp.rhs[k] << ","
          << sp.errors[k] << "," << sp.cpus[k] << "\n";
    }
  }
}

std::string sci(double v) {
  if (std::isnan(v)) return "–";
  if (std::isinf(v)) return "∞";
  return format("%.2g", v);
}

// The cheapest complete run within `bound` rad, or nullptr.
const Result* cheapest_within(const std::vector<Result>& results, double bound) {
  const Result* best = nullptr;
  for (const Result& r : results) {
    if (r.complete && r.max_error <= bound && (!best || r.cpu < best->cpu)) best = &r;
  }
  return best;
}

// "min–max (median m)" of a sample.
std::string range(const std::vector<double>& v, const char* fmt) {
  if (v.empty()) return "–";
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return format(fmt, *lo) + "–" + format(fmt, *hi) + " (median " + format(fmt, median(v)) + ")";
}

void write_markdown(const std::string& file, const std::vector<ScenarioRun>& runs,
                    int repetitions) {
  std::ofstream out(file);
  out << "Maximum joint-angle error over the output rows against a reference run (per "
         "scenario below), versus the run's cost: wall time and this process's CPU time, "
         "medians of up to "
      << repetitions
      << " runs (`run_scenario` without files; CPU time includes the run's set-up). The "
         "machine is shared, so the wall time includes waiting for a core; the CPU time is "
         "what the run costs on an idle core, and the ratios (× own setting), the ★ front "
         "(no other setting is both cheaper and more accurate) and the cheapest settings use "
         "it. Adaptive tolerances: atol = rtol / 100. Failed: more than --max-steps internal "
         "steps between two output rows (or a solver error).\n\n";
  for (const ScenarioRun& sr : runs) {
    double default_cpu = NAN, default_error = NAN;
    for (const Result& r : sr.results) {
      if (r.candidate.is_default) default_cpu = r.cpu, default_error = r.max_error;
    }
    out << "#### " << sr.name << " (" << sr.loaded.scenario.duration << " s simulated)\n\n";
    out << "Reference: " << describe_reference(sr.reference_settings) << ", " << sr.reference.steps
        << " steps, " << sr.reference.rhs << " right-hand sides, "
        << format("%.0f", sr.reference.wall) << " s" << (sr.reference.cached ? " (cached)" : "")
        << ". The scenario's own setting: " << describe(sr.results.front().candidate) << ", error "
        << sci(default_error) << " rad, " << format("%.1f", 1e3 * default_cpu) << " ms CPU.\n\n";
    out << "| integrator | setting | max error [rad] | worst joint (t) | wall [ms] | CPU [ms] | "
           "× own setting (CPU) | real-time factor (CPU) | steps | RHS |\n"
        << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : sr.results) {
      const IntegratorSettings& s = r.candidate.settings;
      std::string setting;
      if (s.kind == IntegratorKind::fixed_step) {
        setting = "h " + format("%.0e", s.fixed_step);
      } else {
        setting = "rtol " + format("%.0e", s.rtol) + ", atol " + format("%.0e", s.atol);
        if (s.kind == IntegratorKind::cvode_bdf)
          setting += s.max_order ? ", order ≤ " + std::to_string(s.max_order) : "";
      }
      const std::string name = r.candidate.is_default
                                   ? "**own** (" + std::string(to_string(s.kind)) + ")"
                               : r.candidate.integrator == "cvode_bdf2" ? "cvode_bdf, order ≤ 2"
                               : r.candidate.integrator == "reference-check"
                                   ? "reference check (" + std::string(to_string(s.kind)) + ")"
                                   : r.candidate.integrator;
      out << "| " << name << " | " << setting << " | ";
      if (!r.complete) {
        out << "failed | " << csv_field(r.error.substr(0, 60)) << " | "
            << format("%.1f", 1e3 * r.wall) << " | " << format("%.1f", 1e3 * r.cpu) << " | "
            << format("%.2f", r.cpu / default_cpu) << " | – | " << r.steps << " | " << r.rhs
            << " |\n";
        continue;
      }
      out << sci(r.max_error) << (r.pareto ? " ★" : "") << " | " << r.worst_joint << " ("
          << format("%.3g", r.worst_time) << " s) | " << format("%.1f", 1e3 * r.wall) << " | "
          << format("%.1f", 1e3 * r.cpu) << " | " << format("%.2f", r.cpu / default_cpu) << " | "
          << format("%.1f", r.simulated / r.cpu) << "× | " << r.steps << " | " << r.rhs << " |\n";
    }
    out << "\n";
    for (double bound : {1e-3, 1e-4}) {
      if (const Result* best = cheapest_within(sr.results, bound)) {
        out << "Cheapest within " << sci(bound) << " rad: " << describe(best->candidate) << " ("
            << sci(best->max_error) << " rad, " << format("%.1f", 1e3 * best->cpu) << " ms CPU, "
            << format("%.2f", best->cpu / default_cpu) << "× the own setting's).\n";
      } else {
        out << "No setting within " << sci(bound) << " rad.\n";
      }
      out << "\n";
    }
    const Spread& sp = sr.spread;
    if (sp.steps.size() > 1) {
      std::vector<double> errors_e6;
      for (double e : sp.errors) errors_e6.push_back(1e6 * e);
      out << "Run-to-run spread of the own setting: " << sp.steps.size()
          << " runs with rtol and atol multiplied by 1 + k·1e-8 (k = 0 … " << sp.steps.size() - 1
          << "): steps " << range(sp.steps, "%.0f") << ", right-hand sides "
          << range(sp.rhs, "%.0f") << ", max error " << range(errors_e6, "%.3g") << " µrad, CPU "
          << range(sp.cpus, "%.1f")
          << " ms. Differences between single runs of nearby settings within this spread are "
             "luck: CVODE's discrete decisions (step-size changes, Jacobian and matrix updates, "
             "order) turn rounding-level differences into different step sequences.\n\n";
    }
  }
}

std::string resolve_scenario(const std::string& arg) {
  if (arg.find('/') != std::string::npos || arg.ends_with(".yaml")) return arg;
  return std::string(ALLMIN_SCENARIO_DIR) + "/" + arg + ".yaml";
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(std::stod(item));
  }
  return out;
}

int run(int argc, char** argv) {
  CLI::App app{
      "allmin_accuracy_cost: max joint-angle error against a tight-tolerance reference versus "
      "wall time, per integrator and tolerance (issue 8). Writes accuracy_cost.csv and "
      "accuracy_cost.md (and accuracy_cost.png with --plot) into --out."};
  std::vector<std::string> scenario_args{"braking", "arm-flexion"};
  std::string out_dir = "build/perf", cache_dir = ALLMIN_DEFAULT_CACHE_DIR;
  std::string reference_default = "cvode:1e-10";
  double atol_ratio = 0.01;
  int repetitions = 3;
  double repeat_below = 5;
  long max_steps = 20000;
  std::string rtol_list = "1e-3,1e-4,1e-5,1e-6,1e-7,1e-8";
  std::string step_list = "2e-4,1e-4,5e-5,2e-5,1e-5";
  int spread_runs = 8;
  bool regenerate = false, plot = false, quick = false, reference_only = false;
  std::vector<std::string> reference_overrides;
  app.add_option("-s,--scenario", scenario_args,
                 "scenario names (scenarios/<name>.yaml) or files; default braking, arm-flexion");
  app.add_option("-o,--out", out_dir, "output folder (created)")->capture_default_str();
  app.add_option("--cache", cache_dir, "reference cache folder")->capture_default_str();
  app.add_option("--reference", reference_default,
                 "the reference run: cvode:TOL (CVODE BDF, rtol = atol = TOL) or rk4:STEP "
                 "(fixed-step RK4)")
      ->capture_default_str();
  app.add_option("--reference-for", reference_overrides,
                 "NAME=SPEC: another reference for scenario NAME (repeatable)");
  app.add_option("--rtol", rtol_list, "adaptive integrators' rtols, comma-separated")
      ->capture_default_str();
  app.add_option("--atol-ratio", atol_ratio, "atol = rtol * this")->capture_default_str();
  app.add_option("--steps", step_list, "fixed_step step sizes [s], comma-separated")
      ->capture_default_str();
  app.add_option("-r,--repetitions", repetitions, "timed runs per setting (median)")
      ->capture_default_str();
  app.add_option("--repeat-below", repeat_below,
                 "repeat a setting only if its first run took less than this [s]")
      ->capture_default_str();
  app.add_option("--max-steps", max_steps,
                 "a candidate fails after this many internal steps between two output rows "
                 "(CVODE at tight tolerances crawls through braking's contact switches)")
      ->capture_default_str();
  app.add_option("--spread", spread_runs,
                 "reruns of the own setting with tolerances times 1 + k 1e-8 (the run-to-run "
                 "spread of step counts and error); 0 or 1: none")
      ->capture_default_str();
  app.add_flag("--quick", quick, "one timed run per setting (for development)");
  app.add_flag("--regenerate", regenerate, "recompute the references even if cached");
  app.add_flag("--reference-only", reference_only, "compute or check the references and stop");
  app.add_flag("--plot", plot, "also accuracy_cost.png (/usr/bin/python3 + matplotlib)");
  CLI11_PARSE(app, argc, argv);
  if (quick) repetitions = 1;
  repetitions = std::max(1, repetitions);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const auto start = Clock::now();

  std::vector<ScenarioRun> runs;
  fs::create_directories(cache_dir);
  for (const std::string& arg : scenario_args) {
    ScenarioRun sr;
    sr.file = resolve_scenario(arg);
    sr.name = fs::path(sr.file).stem().string();
    sr.loaded = load_scenario(sr.file);
    std::string spec = reference_default;
    for (const std::string& o : reference_overrides) {
      const size_t eq = o.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--reference-for " + o);
      if (o.substr(0, eq) == sr.name) spec = o.substr(eq + 1);
    }
    sr.reference_settings = parse_reference(spec);
    std::ostringstream key;
    key << kEquationsVersion << "\n--scenario--\n"
        << read_text(sr.file) << "\n--model--\n"
        << read_text(sr.loaded.scenario.model_file) << "\n--reference--\n"
        << describe_reference(sr.reference_settings);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key.str())));
    sr.cache_file = (fs::path(cache_dir) / (sr.name + "-" + hex + ".txt")).string();
    runs.push_back(std::move(sr));
  }

  // References: cached, else computed in parallel (one thread per scenario, at most one per
  // core at a time), with progress every few seconds.
  std::vector<size_t> missing;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!regenerate && read_reference(runs[i].cache_file, runs[i].reference)) {
      std::printf("reference %s (%s): cached (%s; %ld steps, %.0f s when computed)\n",
                  runs[i].name.c_str(), describe_reference(runs[i].reference_settings).c_str(),
                  runs[i].cache_file.c_str(), runs[i].reference.steps, runs[i].reference.wall);
    } else {
      missing.push_back(i);
    }
  }
  if (!missing.empty()) {
    struct Progress {
      std::atomic<double> t{0}, step{0};
      std::atomic<long> steps{0};
    };
    std::vector<Progress> progress(runs.size());
    std::vector<std::atomic<bool>> finished(runs.size());
    for (auto& f : finished) f = false;
    std::atomic<size_t> next{0};
    std::mutex print;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const size_t nthreads = std::min<size_t>(missing.size(), cores);
    std::printf("reference: computing %zu on %zu thread(s)\n", missing.size(), nthreads);
    std::vector<std::thread> threads;
    for (size_t t = 0; t < nthreads; ++t) {
      threads.emplace_back([&] {
        for (size_t k; (k = next++) < missing.size();) {
          ScenarioRun& sr = runs[missing[k]];
          Progress& p = progress[missing[k]];
          RunSummary summary;
          const auto t0 = Clock::now();
          const IntegratorSettings& tight = sr.reference_settings;
          // The observer makes CVODE return after every step (ONE_STEP mode); the solution is
          // the same up to round-off.
          sr.reference.angles = run_angles(sr.loaded, tight, summary, [&](Simulation& sim) {
            sim.set_step_observer([&p](double time, const double*) {
              p.step = time - p.t;
              p.t = time;
              ++p.steps;
            });
          });
          sr.reference.steps = summary.steps;
          sr.reference.rhs = summary.rhs_evaluations;
          sr.reference.wall = seconds_since(t0);
          finished[missing[k]] = true;
          std::lock_guard lock(print);
          if (!summary.complete) {
            std::printf("reference %s FAILED: %s\n", sr.name.c_str(), summary.error.c_str());
            continue;
          }
          write_reference(sr.cache_file, sr.reference);
          std::printf("reference %s: done, %ld steps, %ld rhs, %.0f s -> %s\n", sr.name.c_str(),
                      summary.steps, summary.rhs_evaluations, sr.reference.wall,
                      sr.cache_file.c_str());
        }
      });
    }
    // Progress lines until every missing reference has finished.
    double last = 0;
    for (;;) {
      bool all = true;
      for (size_t i : missing) all = all && finished[i];
      if (all) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      if (seconds_since(start) - last < 10) continue;
      last = seconds_since(start);
      std::lock_guard lock(print);
      std::printf("reference: %.0f s elapsed:", last);
      for (size_t i : missing) {
        if (finished[i]) {
          std::printf("  %s done;", runs[i].name.c_str());
          continue;
        }
        std::printf("  %s t = %.4f of %g s (%.0f %%), %ld steps, last step %.2g s;",
                    runs[i].name.c_str(), progress[i].t.load(), runs[i].loaded.scenario.duration,
                    100 * progress[i].t / runs[i].loaded.scenario.duration,
                    progress[i].steps.load(), progress[i].step.load());
      }
      std::printf("\n");
    }
    for (std::thread& t : threads) t.join();
    for (size_t i : missing) {
      if (runs[i].reference.angles.rows.empty()) return 1;
    }
  }
  if (reference_only) return 0;

  // The candidates, one at a time.
  const std::vector<double> rtols = parse_list(rtol_list), steps = parse_list(step_list);
  for (ScenarioRun& sr : runs) {
    const std::vector<Candidate> list =
        candidates(sr.loaded.scenario, sr.reference_settings, rtols, steps, atol_ratio, max_steps);
    {  // an untimed warm-up run of the scenario's own setting (caches, page faults)
      RunSummary warm_up;
      run_angles(sr.loaded, list.front().settings, warm_up);
    }
    for (size_t i = 0; i < list.size(); ++i) {
      Result r;
      r.candidate = list[i];
      for (int rep = 0; rep < repetitions; ++rep) {
        RunSummary summary;
        const double cpu0 = cpu_seconds();
        const Angles angles = run_angles(sr.loaded, r.candidate.settings, summary);
        r.cpus.push_back(cpu_seconds() - cpu0);
        r.walls.push_back(summary.wall_time);
        if (rep == 0) {
          r.complete = summary.complete;
          r.error = summary.error;
          r.steps = summary.steps;
          r.rhs = summary.rhs_evaluations;
          r.simulated = summary.simulated_time;
          if (r.complete) compare(angles, sr.reference, sr.loaded.scenario.output_rate, r);
        }
        if (!r.complete || summary.wall_time > repeat_below) break;
      }
      r.wall = median(r.walls);
      r.cpu = median(r.cpus);
      std::printf("[%s %zu/%zu] %-44s %s rad  %8.1f ms wall %8.1f ms CPU (%zu run%s)%s\n",
                  sr.name.c_str(), i + 1, list.size(),
                  (describe(r.candidate) + (r.candidate.is_default ? " (own)" : "")).c_str(),
                  r.complete ? sci(r.max_error).c_str() : "failed", 1e3 * r.wall, 1e3 * r.cpu,
                  r.walls.size(), r.walls.size() == 1 ? "" : "s",
                  r.complete ? "" : ("  " + r.error.substr(0, 80)).c_str());
      sr.results.push_back(std::move(r));
    }
    mark_pareto(sr.results);
    for (int k = 0; spread_runs > 1 && k < spread_runs; ++k) {
      IntegratorSettings settings = list.front().settings;
      const double factor = 1 + 1e-8 * k;
      settings.rtol *= factor;
      settings.atol *= factor;
      for (double& a : settings.atol_per_state) a *= factor;
      RunSummary summary;
      const double cpu0 = cpu_seconds();
      const Angles angles = run_angles(sr.loaded, settings, summary);
      const double cpu = cpu_seconds() - cpu0;
      if (!summary.complete) {
        std::printf("[%s spread %d] failed: %s\n", sr.name.c_str(), k, summary.error.c_str());
        continue;
      }
      Result r;
      compare(angles, sr.reference, sr.loaded.scenario.output_rate, r);
      sr.spread.factors.push_back(factor);
      sr.spread.steps.push_back(static_cast<double>(summary.steps));
      sr.spread.rhs.push_back(static_cast<double>(summary.rhs_evaluations));
      sr.spread.errors.push_back(r.max_error);
      sr.spread.cpus.push_back(1e3 * cpu);
      std::printf("[%s spread %d/%d] tolerances x (1 + %.0e): %ld steps, %ld rhs, %s rad\n",
                  sr.name.c_str(), k + 1, spread_runs, factor - 1, summary.steps,
                  summary.rhs_evaluations, sci(r.max_error).c_str());
    }
  }

  fs::create_directories(out_dir);
  const std::string csv = (fs::path(out_dir) / "accuracy_cost.csv").string();
  const std::string md = (fs::path(out_dir) / "accuracy_cost.md").string();
  write_csv(csv, runs);
  write_spread_csv((fs::path(out_dir) / "accuracy_spread.csv").string(), runs);
  write_markdown(md, runs, repetitions);
  std::printf("wrote %s and %s (%.0f s)\n", csv.c_str(), md.c_str(), seconds_since(start));
  if (plot) {
    const std::string png = (fs::path(out_dir) / "accuracy_cost.png").string();
    const std::string command = std::string("/usr/bin/python3 '") + ALLMIN_BENCH_DIR +
                                "/plot_accuracy_cost.py' '" + csv + "' '" + png + "'";
    if (std::system(command.c_str()) != 0) {
      std::fprintf(stderr, "plot failed: %s\n", command.c_str());
      return 1;
    }
    std::printf("wrote %s\n", png.c_str());
  }
  return 0;
}

}  // namespace
}  // namespace allmin

int main(int argc, char** argv) {
  try {
    return allmin::run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "allmin_accuracy_cost: %s\n", e.what());
    return 1;
  }
}
