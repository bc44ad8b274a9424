#include "allmin/scenario/controllers_section.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "allmin/model_file/edit_distance.hpp"

namespace allmin {
namespace {

using yaml::MapReader;

const std::vector<std::string> kLambdaKeys = {"kind",  "muscles", "kp",      "kd",
                                              "delay", "lambda",  "dlambda", "onset"};
const std::vector<std::string> kReflexKeys = {"kind",  "muscles",   "threshold",
                                              "delay", "reference", "onset"};

// The muscle named by `node`, or a ModelError with the nearest name as a suggestion.
int muscle_of(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
              const Model& model) {
  const std::string name = reader.string(node, field);
  const int id = model.muscle_id(name);
  if (id >= 0) return id;
  reader.fail(node, field,
              "no muscle named " + echo(name) + did_you_mean(name, model.muscle_names));
}

// A per-muscle value: a number for all, or a map {MUSCLE: number} over the controller's muscles
// (the others keep their default). `read` checks one number.
template <class Read, class Set>
void per_muscle(const yaml::Reader& reader, const YAML::Node& node, const std::string& field,
                const Model& model, const std::vector<int>& muscles, Read read, Set set) {
  if (!node.IsMap()) {
    const double value = read(node, field);
    for (size_t i = 0; i < muscles.size(); ++i) set(i, value);
    return;
  }
  MapReader map(reader, node, field, {});
  for (const auto& item : node) {
    const std::string key_field = map.field(item.first.as<std::string>());
    const int m = muscle_of(reader, item.first, key_field, model);
    const auto at = std::find(muscles.begin(), muscles.end(), m);
    if (at == muscles.end()) {
      reader.fail(item.first, key_field,
                  "muscle '" + model.muscle_names[m] + "' is not among this controller's muscles");
    }
    set(static_cast<size_t>(at - muscles.begin()), read(item.second, key_field));
  }
}

// A located error unless low <= v <= high (docs/scenario-format.md, Ranges).
void within(const yaml::Reader& reader, const YAML::Node& n, const std::string& field, double v,
            double low, double high, const char* unit) {
  if (v >= low && v <= high) return;
  std::ostringstream rule;
  rule << "must be in [" << low << ", " << high << "]" << (*unit ? " " : "") << unit << ", got "
       << n.Scalar() << " (docs/scenario-format.md, Ranges)";
  reader.fail(n, field, rule.str());
}

// The gains' ranges: u saturates at 1 once kp (l_CE - lambda) / l_CEopt >= 1, so kp = 1e4
// switches at a stretch of 1e-4 l_CEopt (5 um) and beyond it is a switch, not a gain (the run
// crawls: kp 1.8e19 ran for minutes); negative gains are positive feedback. kd so (a time,
// 100 s); dlambda within 10 m/s (fibres shorten at up to about 1 m/s).
struct Gain {
  const char* key;
  double LambdaParameters::*member;
  double low, high;
  const char* unit;
};
constexpr Gain kGains[] = {{"kp", &LambdaParameters::kp, 0, 1e4, ""},
                           {"kd", &LambdaParameters::kd, 0, 100, "s"},
                           {"dlambda", &LambdaParameters::dlambda, -10, 10, "m/s"}};

}  // namespace

std::vector<ControllerSpec> read_controllers(const yaml::Reader& reader, const YAML::Node& node,
                                             const std::string& field, const Model& model,
                                             const IntegratorSettings& integrator) {
  reader.require_sequence(node, field);
  std::vector<ControllerSpec> out;
  std::vector<int> owner(model.nmuscle(), -1);  // the controller of each muscle
  for (size_t c = 0; c < node.size(); ++c) {
    std::ostringstream entry_field;
    entry_field << field << "[" << c << "]";
    const std::string f = entry_field.str();
    std::vector<std::string> all_keys = kLambdaKeys;
    all_keys.insert(all_keys.end(), {"threshold", "reference"});
    MapReader e(reader, node[c], f, all_keys);
    ControllerSpec spec;
    const std::string kind =
        reader.choice(e.required("kind"), e.field("kind"), {"lambda", "hybrid", "reflex"});
    spec.kind = kind == "lambda"   ? ControllerKind::lambda
                : kind == "hybrid" ? ControllerKind::hybrid
                                   : ControllerKind::reflex;
    const std::vector<std::string>& keys =
        spec.kind == ControllerKind::reflex ? kReflexKeys : kLambdaKeys;
    for (const auto& item : node[c]) {
      const std::string key = item.first.as<std::string>();
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        reader.fail(item.first, e.field(key),
                    "'" + key + "' does not apply to a " + kind + " controller");
      }
    }

    // Muscles: 'all' (default) or a list of names.
    const bool listed = e.has("muscles");
    const YAML::Node muscles = listed ? e.optional("muscles") : node[c];
    if (!listed || (muscles.IsScalar() && muscles.Scalar() == "all")) {
      for (int m = 0; m < model.nmuscle(); ++m) spec.muscles.push_back(m);
    } else {
      if (!muscles.IsSequence()) {
        reader.fail(muscles, e.field("muscles"), "expected 'all' or a list of muscle names");
      }
      for (size_t i = 0; i < muscles.size(); ++i) {
        std::ostringstream item_field;
        item_field << e.field("muscles") << "[" << i << "]";
        const int m = muscle_of(reader, muscles[i], item_field.str(), model);
        if (std::find(spec.muscles.begin(), spec.muscles.end(), m) != spec.muscles.end()) {
          reader.fail(muscles[i], item_field.str(),
                      "muscle '" + model.muscle_names[m] + "' is listed twice");
        }
        spec.muscles.push_back(m);
      }
      if (spec.muscles.empty()) reader.fail(muscles, e.field("muscles"), "lists no muscle");
    }
    for (const int m : spec.muscles) {
      if (owner[m] >= 0) {
        std::ostringstream message;
        message << "muscle '" << model.muscle_names[m] << "' already has a controller (" << field
                << "[" << owner[m] << "])";
        reader.fail(muscles, e.field("muscles"), message.str());
      }
      owner[m] = static_cast<int>(c);
    }

    if (e.has("delay")) {
      const YAML::Node delay = e.optional("delay");
      spec.delay = reader.non_negative(delay, e.field("delay"));
      // Neural delays are 10-200 ms; the history of accepted steps grows with the delay.
      within(reader, delay, e.field("delay"), spec.delay, 0, 10, "s");
      if (integrator.kind == IntegratorKind::fixed_step && spec.delay > 0 &&
          integrator.fixed_step > spec.delay) {
        reader.fail(delay, e.field("delay"),
                    "is shorter than the fixed integrator step; a delayed signal must come from "
                    "accepted steps");
      }
    }
    if (e.has("onset")) spec.onset = reader.non_negative(e.optional("onset"), e.field("onset"));
    const auto positive = [&](const YAML::Node& n, const std::string& nf) {
      return reader.positive(n, nf);
    };
    // 'initial' (the default) or a per-muscle length map.
    const auto lengths = [&](const char* key, auto set) {
      if (!e.has(key)) return;
      const YAML::Node n = e.optional(key);
      if (n.IsScalar() && n.Scalar() == "initial") return;
      if (!n.IsMap()) {
        reader.fail(n, e.field(key), "expected 'initial' or a map {MUSCLE: length in m}");
      }
      per_muscle(reader, n, e.field(key), model, spec.muscles, positive, set);
    };
    if (spec.kind == ControllerKind::reflex) {
      spec.reflex.assign(spec.muscles.size(), ReflexParameters{});
      if (e.has("threshold")) {
        // A strain threshold above 10 (1000 %) never fires.
        const auto threshold = [&](const YAML::Node& n, const std::string& nf) {
          const double v = reader.positive(n, nf);
          within(reader, n, nf, v, 0, 10, "");
          return v;
        };
        per_muscle(reader, e.optional("threshold"), e.field("threshold"), model, spec.muscles,
                   threshold, [&](size_t i, double v) { spec.reflex[i].threshold = v; });
      }
      lengths("reference", [&](size_t i, double v) { spec.reflex[i].reference = v; });
    } else {
      spec.lambda.assign(spec.muscles.size(), LambdaParameters{});
      for (const Gain& gain : kGains) {
        if (!e.has(gain.key)) continue;
        const auto bounded = [&](const YAML::Node& n, const std::string& nf) {
          const double v = reader.number(n, nf);
          within(reader, n, nf, v, gain.low, gain.high, gain.unit);
          return v;
        };
        per_muscle(reader, e.optional(gain.key), e.field(gain.key), model, spec.muscles, bounded,
                   [&](size_t i, double v) { spec.lambda[i].*gain.member = v; });
      }
      lengths("lambda", [&](size_t i, double v) { spec.lambda[i].lambda = v; });
    }
    out.push_back(std::move(spec));
  }
  return out;
}

}  // namespace allmin
