// The OpenSim export read back into Simbody, the engine under OpenSim: a small reader
// (tinyxml2) builds the multibody tree from the .osim document alone the way OpenSim's
// CustomJoint and WeldJoint do (MobilizedBody::FunctionBased with the SpatialTransform's six
// functions and axes between the joint's two PhysicalOffsetFrames, orientations as body-fixed
// X-Y-Z angles), and its body poses, mass matrix and muscle path lengths are compared with
// allmin's at random states. This checks what the structural test in
// tests/python/test_cli_export.py cannot: that the document's numbers and the CustomJoint
// rotation sequence reproduce our kinematics, inertias and paths. Tolerances as in
// mujoco_oracle_test.cpp: both sides are exact to rounding.
#include <Simbody.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "allmin/export/osim_export.hpp"
#include "allmin/multibody/dynamics.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "random_models.hpp"

namespace allmin {
namespace {

using tinyxml2::XMLElement;

std::vector<double> numbers(const XMLElement* e) {
  std::vector<double> out;
  if (e == nullptr || e->GetText() == nullptr) return out;
  std::istringstream in(e->GetText());
  for (double x; in >> x;) out.push_back(x);
  return out;
}

SimTK::Vec3 vec3(const XMLElement* e) {
  const std::vector<double> v = numbers(e);
  EXPECT_EQ(v.size(), 3u) << (e ? e->Name() : "missing element");
  return v.size() == 3 ? SimTK::Vec3(v[0], v[1], v[2]) : SimTK::Vec3(0);
}

std::string text(const XMLElement* e) {
  return e && e->GetText() ? std::string(e->GetText()) : std::string();
}

// The frame of an offset: body-fixed X-Y-Z angles, as OpenSim's PhysicalOffsetFrame.
SimTK::Transform offset_transform(const XMLElement* frame) {
  const SimTK::Vec3 a = vec3(frame->FirstChildElement("orientation"));
  return SimTK::Transform(SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1],
                                          SimTK::YAxis, a[2], SimTK::ZAxis),
                          vec3(frame->FirstChildElement("translation")));
}

class OsimTree {
 public:
  explicit OsimTree(const std::string& document) : matter_(system_), forces_(system_) {
    EXPECT_EQ(xml_.Parse(document.c_str()), tinyxml2::XML_SUCCESS) << xml_.ErrorStr();
    const XMLElement* model = xml_.FirstChildElement("OpenSimDocument")->FirstChildElement("Model");
    mobods_["/ground"] = matter_.Ground();
    for (const XMLElement* b =
             model->FirstChildElement("BodySet")->FirstChildElement("objects")->FirstChildElement(
                 "Body");
         b; b = b->NextSiblingElement("Body")) {
      bodies_["/bodyset/" + std::string(b->Attribute("name"))] = b;
    }
    std::vector<const XMLElement*> joints;
    for (const XMLElement* j = model->FirstChildElement("JointSet")
                                   ->FirstChildElement("objects")
                                   ->FirstChildElement();
         j; j = j->NextSiblingElement()) {
      joints.push_back(j);
    }
    // Parents before children, whatever the document's order.
    for (size_t built = 0, pass = 0; built < joints.size() && pass < joints.size(); ++pass) {
      for (const XMLElement*& j : joints) {
        if (j != nullptr && add_joint(j)) {
          j = nullptr;
          ++built;
        }
      }
    }
    EXPECT_EQ(mobods_.size(), bodies_.size() + 1) << "a body is not reached by the joints";
    for (const XMLElement* m = model->FirstChildElement("ForceSet")
                                   ->FirstChildElement("objects")
                                   ->FirstChildElement("Thelen2003Muscle");
         m; m = m->NextSiblingElement("Thelen2003Muscle")) {
      std::vector<std::pair<std::string, SimTK::Vec3>> points;
      for (const XMLElement* p = m->FirstChildElement("GeometryPath")
                                     ->FirstChildElement("PathPointSet")
                                     ->FirstChildElement("objects")
                                     ->FirstChildElement("PathPoint");
           p; p = p->NextSiblingElement("PathPoint")) {
        points.emplace_back(text(p->FirstChildElement("socket_parent_frame")),
                            vec3(p->FirstChildElement("location")));
      }
      paths_[m->Attribute("name")] = points;
    }
    system_.realizeTopology();
    state_ = system_.getDefaultState();
  }

  bool has_coordinate(const std::string& name) const { return coordinates_.count(name) > 0; }

  void set_q(const std::string& coordinate, double value) {
    const auto& [mobod, k] = coordinates_.at(coordinate);
    mobods_.at(mobod).setOneQ(state_, SimTK::MobilizerQIndex(k), value);
  }
  void realize() { system_.realize(state_, SimTK::Stage::Position); }

  SimTK::Transform pose(const std::string& body) const {
    return mobods_.at("/bodyset/" + body).getBodyTransform(state_);
  }
  int u_index(const std::string& coordinate) const {
    const auto& [mobod, k] = coordinates_.at(coordinate);
    return mobods_.at(mobod).getFirstUIndex(state_) + k;
  }
  SimTK::Matrix mass_matrix() const {
    SimTK::Matrix M;
    matter_.calcM(state_, M);
    return M;
  }
  // GeometryPath length through fixed path points: the sum of the segments.
  double path_length(const std::string& muscle) const {
    const auto& points = paths_.at(muscle);
    double length = 0;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      const SimTK::Vec3 a = mobods_.at(points[i].first).getBodyTransform(state_) * points[i].second;
      const SimTK::Vec3 b =
          mobods_.at(points[i + 1].first).getBodyTransform(state_) * points[i + 1].second;
      length += (b - a).norm();
    }
    return length;
  }
  size_t muscle_count() const { return paths_.size(); }

 private:
  // The frame a joint socket names (relative: one of the joint's own frames): its body's path
  // and its transform in that body.
  std::pair<std::string, SimTK::Transform> socket_frame(const XMLElement* joint,
                                                        const char* socket) const {
    const std::string name = text(joint->FirstChildElement(socket));
    for (const XMLElement* f =
             joint->FirstChildElement("frames")->FirstChildElement("PhysicalOffsetFrame");
         f; f = f->NextSiblingElement("PhysicalOffsetFrame")) {
      if (name == f->Attribute("name")) {
        return {text(f->FirstChildElement("socket_parent")), offset_transform(f)};
      }
    }
    ADD_FAILURE() << joint->Attribute("name") << ": " << socket << " '" << name << "' not found";
    return {"", SimTK::Transform()};
  }

  SimTK::Body::Rigid rigid_body(const XMLElement* b) const {
    const double mass = std::stod(text(b->FirstChildElement("mass")));
    const SimTK::Vec3 com = vec3(b->FirstChildElement("mass_center"));
    const std::vector<double> I = numbers(b->FirstChildElement("inertia"));
    EXPECT_EQ(I.size(), 6u);
    const SimTK::Inertia I_com(SimTK::Vec3(I[0], I[1], I[2]), SimTK::Vec3(I[3], I[4], I[5]));
    return SimTK::Body::Rigid(
        SimTK::MassProperties(mass, com, I_com.shiftFromMassCenter(com, mass)));
  }

  bool add_joint(const XMLElement* joint) {
    const auto [parent, X_PF] = socket_frame(joint, "socket_parent_frame");
    const auto [child, X_BM] = socket_frame(joint, "socket_child_frame");
    if (mobods_.count(parent) == 0) return false;
    const SimTK::Body::Rigid body = rigid_body(bodies_.at(child));
    const std::string type = joint->Name();
    if (type == "WeldJoint") {
      mobods_[child] = SimTK::MobilizedBody::Weld(mobods_.at(parent), X_PF, body, X_BM);
      return true;
    }
    EXPECT_EQ(type, "CustomJoint");
    std::map<std::string, int> index;
    for (const XMLElement* c =
             joint->FirstChildElement("coordinates")->FirstChildElement("Coordinate");
         c; c = c->NextSiblingElement("Coordinate")) {
      const int k = static_cast<int>(index.size());
      index[c->Attribute("name")] = k;
      coordinates_[c->Attribute("name")] = {child, k};
    }
    SimTK::Array_<const SimTK::Function*> functions;
    SimTK::Array_<SimTK::Array_<int>> arguments;
    SimTK::Array_<SimTK::Vec3> axes;
    for (const XMLElement* a =
             joint->FirstChildElement("SpatialTransform")->FirstChildElement("TransformAxis");
         a; a = a->NextSiblingElement("TransformAxis")) {
      axes.push_back(vec3(a->FirstChildElement("axis")));
      std::istringstream names(text(a->FirstChildElement("coordinates")));
      SimTK::Array_<int> args;
      for (std::string n; names >> n;) args.push_back(index.at(n));
      if (const XMLElement* f = a->FirstChildElement("LinearFunction")) {
        const std::vector<double> c = numbers(f->FirstChildElement("coefficients"));
        EXPECT_EQ(c.size(), args.size() + 1);
        functions.push_back(
            new SimTK::Function::Linear(SimTK::Vector(static_cast<int>(c.size()), c.data())));
      } else {
        const XMLElement* f0 = a->FirstChildElement("Constant");
        EXPECT_NE(f0, nullptr);
        functions.push_back(new SimTK::Function::Constant(
            std::stod(text(f0->FirstChildElement("value"))), static_cast<int>(args.size())));
      }
      arguments.push_back(args);
    }
    EXPECT_EQ(functions.size(), 6u);
    // The MobilizedBody owns the functions from here on.
    mobods_[child] = SimTK::MobilizedBody::FunctionBased(mobods_.at(parent), X_PF, body, X_BM,
                                                         static_cast<int>(index.size()), functions,
                                                         arguments, axes);
    return true;
  }

  tinyxml2::XMLDocument xml_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::map<std::string, SimTK::MobilizedBody> mobods_;
  std::map<std::string, const XMLElement*> bodies_;
  std::map<std::string, std::pair<std::string, int>> coordinates_;  // -> (body path, q index)
  std::map<std::string, std::vector<std::pair<std::string, SimTK::Vec3>>> paths_;
  SimTK::State state_;
};

struct Worst {
  double position = 0, orientation = 0, M = 0, length = 0;
};

Worst compare(const Model& model, std::mt19937& rng, int states) {
  OsimTree tree(to_osim(model));
  for (int d = 0; d < model.nv; ++d) {
    EXPECT_TRUE(tree.has_coordinate(model.dof_names[d])) << model.dof_names[d];
  }
  EXPECT_EQ(tree.muscle_count(), static_cast<size_t>(model.nmuscle()));
  Data data(model);
  Worst worst;
  Eigen::VectorXd q, qd;
  for (int s = 0; s < states; ++s) {
    test::random_state(model, rng, q, qd);
    for (int d = 0; d < model.nv; ++d) tree.set_q(model.dof_names[d], q[d]);
    tree.realize();
    kinematics_position(model, data, q);
    muscle_paths(model, data);
    for (int b = 0; b < model.nbody(); ++b) {
      const SimTK::Transform X = tree.pose(model.body_names[b]);
      for (int r = 0; r < 3; ++r) {
        worst.position = std::max(worst.position, std::abs(X.p()[r] - data.body_pose[b].p[r]));
        for (int c = 0; c < 3; ++c) {
          worst.orientation =
              std::max(worst.orientation, std::abs(X.R()[r][c] - data.body_pose[b].R(r, c)));
        }
      }
    }
    const SimTK::Matrix M = tree.mass_matrix();
    const Eigen::MatrixXd& ours = mass_matrix(model, data, q);
    double scale = 1;
    for (int i = 0; i < model.nv; ++i)
      for (int j = 0; j < model.nv; ++j) scale = std::max(scale, std::abs(ours(i, j)));
    for (int i = 0; i < model.nv; ++i) {
      for (int j = 0; j < model.nv; ++j) {
        const double sb = M(tree.u_index(model.dof_names[i]), tree.u_index(model.dof_names[j]));
        worst.M = std::max(worst.M, std::abs(sb - ours(i, j)) / scale);
      }
    }
    for (int i = 0; i < model.nmuscle(); ++i) {
      worst.length = std::max(
          worst.length, std::abs(tree.path_length(model.muscle_names[i]) - data.muscle_length[i]));
    }
  }
  return worst;
}

void expect_agreement(const Worst& worst, const char* what, bool with_muscles = true) {
  EXPECT_LT(worst.position, 1e-12);
  EXPECT_LT(worst.orientation, 1e-12);
  EXPECT_LT(worst.M, 1e-9);
  EXPECT_LT(worst.length, 1e-9);
  std::printf(
      "%s, .osim read into Simbody, max deviation: body position %.2e m, rotation %.2e, "
      "M %.2e (rel)",
      what, worst.position, worst.orientation, worst.M);
  if (with_muscles) std::printf(", path length %.2e m", worst.length);
  std::printf("\n");
  testing::Test::RecordProperty("max_position", std::to_string(worst.position));
  testing::Test::RecordProperty("max_rel_M", std::to_string(worst.M));
  testing::Test::RecordProperty("max_path_length", std::to_string(worst.length));
}

TEST(OsimSimbody, BundledModel) {
  const Model model = load_model(bundled_model_path());
  std::mt19937 rng(21);
  expect_agreement(compare(model, rng, 200), "bundled model");
}

TEST(OsimSimbody, RandomTrees) {
  // Random axes, rotated joint frames and root, full inertias and welded (fixed) joints.
  std::mt19937 rng(22);
  Worst worst;
  for (int t = 0; t < 12; ++t) {
    test::RandomTreeOptions options;
    options.bodies = 3 + t;
    const Model model =
        load_model(test::write_temp("random_tree.yaml", test::random_tree_yaml(rng, options)));
    const Worst w = compare(model, rng, 20);
    worst.position = std::max(worst.position, w.position);
    worst.orientation = std::max(worst.orientation, w.orientation);
    worst.M = std::max(worst.M, w.M);
  }
  expect_agreement(worst, "random trees (no muscles)", false);
}

}  // namespace
}  // namespace allmin
