// The scenario's `belts:` section (sections.hpp).
#include <limits>
#include <map>
#include <tuple>

#include "allmin/scenario/sections.hpp"
#include "scenario/section_helpers.hpp"

namespace allmin {
namespace {

using yaml::MapReader;
using namespace scenario_yaml;

// route: [{body, point} | {body, ellipse: {center, rpy, half_axes}}], as a muscle's path.
std::vector<PathPoint> read_route(const yaml::Reader& reader, const YAML::Node& list,
                                  const std::string& field, const Model& model) {
  reader.require_sequence(list, field);
  std::vector<PathPoint> route;
  for (size_t i = 0; i < list.size(); ++i) {
    MapReader e(reader, list[i], indexed(field, i), {"body", "point", "ellipse"});
    PathPoint point;
    point.body = body_ref(reader, e.required("body"), e.field("body"), model);
    if (e.has("ellipse") == e.has("point"))
      reader.fail(e.loc(), indexed(field, i), "give either point (a via point) or ellipse");
    if (const YAML::Node v = present(e, "point"))
      point.center = vec3_in(reader, v, e.field("point"), kLength);
    if (const YAML::Node v = present(e, "ellipse")) {
      MapReader el(reader, v, e.field("ellipse"), {"center", "rpy", "half_axes"});
      point.center = vec3_in(reader, el.required("center"), el.field("center"), kLength);
      if (const YAML::Node rpy = present(el, "rpy"))
        point.rotation = rotation_from_rpy(reader.vec3(rpy, el.field("rpy")) * kDegree);
      point.half_axes = reader.vec2(el.required("half_axes"), el.field("half_axes"));
      const YAML::Node axes = el.required("half_axes");
      for (int k = 0; k < 2; ++k)
        if (!(std::abs(point.half_axes[k]) <= kSize.high))
          in_range(reader, axes[k], indexed(el.field("half_axes"), k), kSize);
    }
    route.push_back(point);
  }
  return route;
}

// retractor: {force, lock: {time} | {acceleration}, spool_out}.
BeltRetractor read_retractor(const yaml::Reader& reader, const YAML::Node& node,
                             const std::string& field, const Scenario& scenario) {
  MapReader r(reader, node, field, {"force", "lock", "spool_out"});
  BeltRetractor retractor;
  retractor.present = true;
  // 10 kN: a pretensioner's peak is 2-4 kN, a comfort force a few N; 10 m of webbing is more
  // than a retractor holds. Their sign rules stay validate_belts'.
  retractor.force = in_range(reader, r.required("force"), r.field("force"), {-1e4, 1e4, "N"});
  if (const YAML::Node v = present(r, "spool_out"))
    retractor.spool_out = in_range(reader, v, r.field("spool_out"), {-10, 10, "m"});
  if (const YAML::Node lock = present(r, "lock")) {
    MapReader l(reader, lock, r.field("lock"), {"time", "acceleration"});
    if (l.has("time") == l.has("acceleration"))
      reader.fail(lock, r.field("lock"), "give either time (s) or acceleration (m/s^2)");
    if (const YAML::Node v = present(l, "time")) {
      retractor.lock_time = reader.number(v, l.field("time"));
      if (!(retractor.lock_time >= 0) || !std::isfinite(retractor.lock_time))
        reader.fail(v, l.field("time"), "must be finite and >= 0");
    } else {
      const YAML::Node threshold = l.required("acceleration");
      const double a = reader.positive(threshold, l.field("acceleration"));
      if (!scenario.root_motion)
        reader.fail(threshold, l.field("acceleration"),
                    "a vehicle-sensitive lock needs a vehicle motion (root.motion)");
      retractor.lock_time = belt_lock_time(scenario.vehicle_motion, a);
    }
  }
  return retractor;
}

}  // namespace

BeltModel read_belts(const yaml::Reader& reader, const YAML::Node& list, const Model& model,
                     const Scenario& scenario) {
  reader.require_sequence(list, "belts");
  BeltModel belts;
  std::map<std::string, int> names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = indexed("belts", i);
    MapReader e(reader, list[i], f,
                {"name", "frame", "start", "end", "route", "stiffness", "damping", "pretension",
                 "slack", "retractor"});
    Belt belt;
    const YAML::Node name = e.required("name");
    belt.name = reader.name(name, e.field("name"));
    if (!names.emplace(belt.name, static_cast<int>(i)).second)
      reader.fail(name, e.field("name"), "duplicate belt name '" + belt.name + "'");
    if (const YAML::Node v = present(e, "frame")) {
      if (reader.choice(v, e.field("frame"), {"world", "vehicle"}) == "world")
        belt.frame = AnchorFrame::world;
    }
    belt.start = vec3_in(reader, e.required("start"), e.field("start"), kLength);
    belt.end = vec3_in(reader, e.required("end"), e.field("end"), kLength);
    if (const YAML::Node v = present(e, "route"))
      belt.route = read_route(reader, v, e.field("route"), model);
    // Webbing is about 1e5 N per unit strain (a steel cable of the same section about 1e7);
    // 1e8 is no belt. Damping up to 1e6 N s; pretension as the retractor's force; slack 10 m.
    belt.stiffness =
        in_range(reader, e.required("stiffness"), e.field("stiffness"), {-1e8, 1e8, "N"});
    const std::tuple<const char*, double*, Range> optional[] = {
        {"damping", &belt.damping, {-1e6, 1e6, "N s"}},
        {"pretension", &belt.pretension, {-1e4, 1e4, "N"}},
        {"slack", &belt.slack, {-10, 10, "m"}}};
    for (const auto& [key, target, range] : optional)
      if (const YAML::Node v = present(e, key)) *target = in_range(reader, v, e.field(key), range);
    if (const YAML::Node v = present(e, "retractor"))
      belt.retractor = read_retractor(reader, v, e.field("retractor"), scenario);
    belts.belts.push_back(std::move(belt));
  }
  try {
    validate_belts(model, belts);  // the values' rules, in belts/ alone
  } catch (const BeltError& e) {
    // At the field where the file gives it (a dotted field: its first key), else the entry.
    const YAML::Node entry = list[e.index()];
    const std::string key = e.field().substr(0, e.field().find_first_of(".["));
    const YAML::Node value = entry[key];
    reader.fail(value ? value : entry, indexed("belts", e.index()) + "." + e.field(), e.rule());
  }
  return belts;
}

}  // namespace allmin
