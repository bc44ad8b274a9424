// The scenario's `contacts:` and `loads:` sections (sections.hpp).
#include <map>
#include <tuple>

#include "allmin/scenario/sections.hpp"
#include "scenario/section_helpers.hpp"

namespace allmin {
namespace {

using yaml::MapReader;
using namespace scenario_yaml;
using Names = std::map<std::string, int>;

void read_planes(const yaml::Reader& reader, const YAML::Node& list, const std::string& field,
                 ContactModel& contacts, Names& planes) {
  reader.require_sequence(list, field);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    MapReader e(reader, list[i], f, {"name", "point", "normal", "frame"});
    ContactPlane plane;
    const YAML::Node name = e.required("name");
    plane.name = reader.name(name, e.field("name"));
    plane.point = vec3_in(reader, e.required("point"), e.field("point"), kLength);
    plane.normal = reader.vec3(e.required("normal"), e.field("normal"));
    if (const YAML::Node frame = present(e, "frame")) {
      if (reader.choice(frame, e.field("frame"), {"world", "vehicle"}) == "vehicle")
        plane.frame = PlaneFrame::vehicle;
    }
    if (!planes.emplace(plane.name, static_cast<int>(i)).second)
      reader.fail(name, e.field("name"), "duplicate plane name '" + plane.name + "'");
    contacts.planes.push_back(plane);
  }
}

void read_spheres(const yaml::Reader& reader, const YAML::Node& list, const std::string& field,
                  const Model& model, ContactModel& contacts, Names& spheres) {
  reader.require_sequence(list, field);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    MapReader e(reader, list[i], f, {"name", "body", "center", "radius", "radii", "rpy"});
    ContactSphere sphere;
    const YAML::Node name = e.required("name");
    sphere.name = reader.name(name, e.field("name"));
    sphere.body = body_ref(reader, e.required("body"), e.field("body"), model);
    sphere.center = vec3_in(reader, e.required("center"), e.field("center"), kLength);
    if (e.has("radii")) {  // an ellipsoid
      if (e.has("radius")) reader.fail(e.loc(), f, "give either radius (a sphere) or radii");
      sphere.radii = vec3_in(reader, e.required("radii"), e.field("radii"), kSize);
      if (const YAML::Node rpy = present(e, "rpy")) {
        sphere.rotation = rotation_from_rpy(reader.vec3(rpy, e.field("rpy")) * kDegree);
      }
    } else {
      if (e.has("rpy")) reader.fail(e.loc(), e.field("rpy"), "only for an ellipsoid (radii)");
      sphere.radius = in_range(reader, e.required("radius"), e.field("radius"), kSize);
    }
    if (!spheres.emplace(sphere.name, static_cast<int>(i)).second)
      reader.fail(name, e.field("name"), "duplicate sphere name '" + sphere.name + "'");
    contacts.spheres.push_back(sphere);
  }
}

void read_pairs(const yaml::Reader& reader, const YAML::Node& list, const std::string& field,
                ContactModel& contacts, Names& planes, Names& spheres) {
  reader.require_sequence(list, field);
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = field + "[" + std::to_string(i) + "]";
    MapReader e(reader, list[i], f,
                {"sphere", "plane", "stiffness", "exponent", "dissipation", "mu_static",
                 "mu_kinetic", "tangential_stiffness", "tangential_damping"});
    ContactPair pair;
    const YAML::Node sphere = e.required("sphere"), plane = e.required("plane");
    const std::string sphere_name = reader.string(sphere, e.field("sphere"));
    const std::string plane_name = reader.string(plane, e.field("plane"));
    if (!spheres.count(sphere_name))
      reader.fail(sphere, e.field("sphere"), "no sphere named '" + sphere_name + "'");
    if (!planes.count(plane_name))
      reader.fail(plane, e.field("plane"), "no plane named '" + plane_name + "'");
    pair.sphere = spheres[sphere_name];
    pair.plane = planes[plane_name];
    ContactLaw& law = pair.law;
    // The ranges' upper ends: far stiffer than steel on steel (Hertz about 1e10 N/m^1.5),
    // exponents of the Hunt-Crossley family (1 linear, 1.5 Hertz), friction coefficients of
    // any real pair (< 2); their sign rules stay validate_contacts'.
    const std::tuple<const char*, double*, Range> fields[] = {
        {"stiffness", &law.stiffness, {-1e12, 1e12, "N/m^n"}},
        {"exponent", &law.exponent, {-5, 5, ""}},
        {"dissipation", &law.dissipation, {-100, 100, "s/m"}},
        {"mu_static", &law.mu_static, {-10, 10, ""}},
        {"mu_kinetic", &law.mu_kinetic, {-10, 10, ""}},
        {"tangential_stiffness", &law.tangential_stiffness, {-1e12, 1e12, "N/m"}},
        {"tangential_damping", &law.tangential_damping, {-1e9, 1e9, "N s/m"}}};
    for (const auto& [key, target, range] : fields)
      if (const YAML::Node v = present(e, key)) *target = in_range(reader, v, e.field(key), range);
    contacts.pairs.push_back(pair);
  }
}

}  // namespace

ContactModel read_contacts(const yaml::Reader& reader, const YAML::Node& node, const Model& model) {
  MapReader m(reader, node, "contacts", {"planes", "spheres", "pairs"});
  ContactModel contacts;
  Names planes, spheres;
  if (const YAML::Node list = present(m, "planes"))
    read_planes(reader, list, m.field("planes"), contacts, planes);
  if (const YAML::Node list = present(m, "spheres"))
    read_spheres(reader, list, m.field("spheres"), model, contacts, spheres);
  if (const YAML::Node list = present(m, "pairs"))
    read_pairs(reader, list, m.field("pairs"), contacts, planes, spheres);
  try {
    validate_contacts(model, contacts);  // the values' rules, in contact/ alone
  } catch (const ContactError& e) {
    // Reported at the entry's field where the file gives it, else at the entry.
    const YAML::Node entry = node[e.list()][e.index()];
    const YAML::Node value = entry[e.field()];
    reader.fail(value ? value : entry,
                "contacts." + e.list() + "[" + std::to_string(e.index()) + "]." + e.field(),
                e.rule());
  }
  return contacts;
}

std::vector<PrescribedLoad> read_loads(const yaml::Reader& reader, const YAML::Node& list,
                                       const Model& model) {
  reader.require_sequence(list, "loads");
  std::vector<PrescribedLoad> loads;
  Names names;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string f = indexed("loads", i);
    MapReader e(reader, list[i], f, {"name", "body", "point", "frame", "force", "torque"});
    PrescribedLoad load;
    const YAML::Node name = e.required("name");
    load.name = reader.name(name, e.field("name"));
    if (!names.emplace(load.name, static_cast<int>(i)).second)
      reader.fail(name, e.field("name"), "duplicate load name '" + load.name + "'");
    load.body = body_ref(reader, e.required("body"), e.field("body"), model);
    if (const YAML::Node v = present(e, "point"))
      load.point = vec3_in(reader, v, e.field("point"), kLength);
    if (const YAML::Node v = present(e, "frame")) {
      load.frame = reader.choice(v, e.field("frame"), {"world", "body"}) == "body" ? Frame::body
                                                                                   : Frame::world;
    }
    if (!e.has("force") && !e.has("torque")) reader.fail(e.loc(), f, "needs a force or a torque");
    // 1 MN and 1e5 N m: 1000 body weights, far beyond any load a body survives.
    if (const YAML::Node v = present(e, "force"))
      load.force = vec3_profile(reader, v, e.field("force"), {-1e6, 1e6, "N"});
    if (const YAML::Node v = present(e, "torque"))
      load.torque = vec3_profile(reader, v, e.field("torque"), {-1e5, 1e5, "N m"});
    loads.push_back(std::move(load));
  }
  return loads;
}

}  // namespace allmin
