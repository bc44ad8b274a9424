// The scenario's `stimulation:` section: u(t) per muscle as a constant, a piecewise-linear
// profile, a pulse or a ramp, or columns of a CSV file (sections.hpp).
#include <filesystem>
#include <fstream>

#include "allmin/io/csv.hpp"
#include "allmin/model_file/edit_distance.hpp"
#include "allmin/scenario/sections.hpp"
#include "scenario/section_helpers.hpp"

namespace allmin {
namespace {

namespace fs = std::filesystem;
using yaml::MapReader;
using namespace scenario_yaml;

// A stimulation in [0, 1].
double stimulation_in_range(const yaml::Reader& reader, const YAML::Node& node,
                            const std::string& field) {
  const double u = reader.non_negative(node, field);
  if (u > 1) reader.fail(node, field, "stimulation must be in [0, 1]");
  return u;
}

// {pulse: {start, duration, value, base, rise}} or {ramp: {start, end, from, to}}, as a
// piecewise-linear profile. A pulse rises and falls linearly over `rise` (default 5 ms):
// a true step would be a discontinuity that every integrator has to find by failing steps.
PiecewiseLinear<double> stimulation_shape(const yaml::Reader& reader, const YAML::Node& node,
                                          const std::string& field) {
  MapReader outer(reader, node, field, {"pulse", "ramp"});
  if (outer.has("pulse") && outer.has("ramp")) reader.fail(node, field, "either pulse or ramp");
  if (outer.has("pulse")) {
    const YAML::Node pulse = outer.required("pulse");
    MapReader p(reader, pulse, outer.field("pulse"),
                {"start", "duration", "value", "base", "rise"});
    const double start = reader.non_negative(p.required("start"), p.field("start"));
    const double duration = reader.positive(p.required("duration"), p.field("duration"));
    const double value = stimulation_in_range(reader, p.required("value"), p.field("value"));
    double base = 0, rise = 0.005;
    if (const YAML::Node b = present(p, "base"))
      base = stimulation_in_range(reader, b, p.field("base"));
    if (const YAML::Node r = present(p, "rise")) rise = reader.positive(r, p.field("rise"));
    if (!(rise < duration)) {
      reader.fail(pulse, p.field("rise"), "must be shorter than the pulse's duration");
    }
    return PiecewiseLinear<double>({start, start + rise, start + duration, start + duration + rise},
                                   {base, value, value, base});
  }
  const YAML::Node ramp = outer.required("ramp");
  MapReader r(reader, ramp, outer.field("ramp"), {"start", "end", "from", "to"});
  const YAML::Node start_node = r.required("start"), end_node = r.required("end");
  const double start = reader.non_negative(start_node, r.field("start"));
  const double end = reader.number(end_node, r.field("end"));
  if (!(end > start)) reader.fail(end_node, r.field("end"), "must be after start");
  const double from = stimulation_in_range(reader, r.required("from"), r.field("from"));
  const double to = stimulation_in_range(reader, r.required("to"), r.field("to"));
  return PiecewiseLinear<double>({start, end}, {from, to});
}

// stimulation.file: a CSV (io/csv.hpp) with a header `time,<muscle>,...` and one row per
// knot; each column becomes that muscle's piecewise-linear u(t). Errors name the CSV file,
// line and column.
void read_stimulation_csv(const yaml::Reader& reader, const YAML::Node& node,
                          const std::string& field, const Model& model,
                          std::vector<PiecewiseLinear<double>>& stimulation) {
  const std::string name = reader.string(node, field);
  const fs::path path =
      fs::path(name).is_absolute() ? fs::path(name) : fs::path(reader.file()).parent_path() / name;
  std::error_code error;
  if (!fs::exists(path, error) && !error) {
    reader.fail_missing(node, field, path.string(),
                        "cannot read " + echo(path.string(), kPathEchoLimit) + " (no such file)");
  }
  std::ifstream in(path);
  if (!in) reader.fail(node, field, "cannot read " + echo(path.string(), kPathEchoLimit));
  CsvReader csv(in, path.string());
  const std::vector<std::string>& header = csv.read_header("time,<muscle>,...");
  if (header[0] != "time") csv.fail(0, "time", "the first column must be 'time'");
  std::vector<int> muscles;
  for (size_t c = 1; c < header.size(); ++c) {
    const int id = model.muscle_id(header[c]);
    if (id < 0) {
      csv.fail(c, header[c],
               "no muscle named " + echo(header[c]) + did_you_mean(header[c], model.muscle_names));
    }
    muscles.push_back(id);
  }
  std::vector<double> times;
  std::vector<std::vector<double>> values(muscles.size());
  while (csv.next_row()) {
    csv.require_header_length();
    for (size_t c = 0; c < header.size(); ++c) {
      const double x = csv.number(c, header[c]);
      if (c == 0) {
        if (!times.empty() && !(x > times.back())) csv.fail(0, "time", "times must increase");
        times.push_back(x);
      } else {
        if (x < 0 || x > 1) csv.fail(c, header[c], "stimulation must be in [0, 1]");
        values[c - 1].push_back(x);
      }
    }
  }
  if (times.empty()) csv.fail_line("no data rows after the header");
  for (size_t c = 0; c < muscles.size(); ++c) {
    stimulation[muscles[c]] = PiecewiseLinear<double>(times, values[c]);
  }
}

// A constant or a piecewise-linear profile {times, values}, a pulse or a ramp, in [0, 1].
PiecewiseLinear<double> profile(const yaml::Reader& reader, const YAML::Node& node,
                                const std::string& field) {
  if (!node.IsMap()) {
    return PiecewiseLinear<double>({0.0}, {stimulation_in_range(reader, node, field)});
  }
  if (node["pulse"] || node["ramp"]) return stimulation_shape(reader, node, field);
  MapReader p(reader, node, field, {"times", "values"});
  const std::vector<double> t = knot_times(reader, p.required("times"), p.field("times"));
  const YAML::Node values = p.required("values");
  reader.require_sequence(values, p.field("values"));
  if (values.size() != t.size()) {
    reader.fail(values, p.field("values"), "needs as many entries as times (at least one)");
  }
  std::vector<double> u;
  for (size_t i = 0; i < t.size(); ++i) {
    u.push_back(stimulation_in_range(reader, values[i], indexed(p.field("values"), i)));
  }
  return PiecewiseLinear<double>(t, u);
}

}  // namespace

std::vector<PiecewiseLinear<double>> default_stimulation(const Model& model) {
  return std::vector<PiecewiseLinear<double>>(model.nmuscle(),
                                              PiecewiseLinear<double>({0.0}, {0.0}));
}

std::vector<PiecewiseLinear<double>> read_stimulation(const yaml::Reader& reader,
                                                      const YAML::Node& node, const Model& model) {
  std::vector<PiecewiseLinear<double>> stimulation = default_stimulation(model);
  MapReader m(reader, node, "stimulation", {});
  if (const YAML::Node d = present(m, "default")) {
    stimulation.assign(model.nmuscle(), profile(reader, d, m.field("default")));
  }
  if (const YAML::Node f = present(m, "file")) {
    read_stimulation_csv(reader, f, m.field("file"), model, stimulation);
  }
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    if (name == "default" || name == "file") continue;
    const int id = model.muscle_id(name);
    if (id < 0) {
      reader.fail(item.first, m.field(name),
                  "no muscle named " + echo(name) + did_you_mean(name, model.muscle_names));
    }
    stimulation[id] = profile(reader, item.second, m.field(name));
  }
  return stimulation;
}

}  // namespace allmin
