// ModelSpec -> Model: the semantic checks (names, kinematic tree, inertia, ranges, paths) and
// the derived constants (inertia tensors, DoF addresses, traversal order).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "allmin/model/muscle_parameters.hpp"
#include "allmin/model_file/edit_distance.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/model_file/parse_model.hpp"
#include "allmin/muscles/mtu.hpp"

#ifndef ALLMIN_SOURCE_MODEL_DIR
#define ALLMIN_SOURCE_MODEL_DIR ""
#endif
#ifndef ALLMIN_INSTALL_MODEL_DIR
#define ALLMIN_INSTALL_MODEL_DIR ""
#endif

namespace allmin {
namespace {

std::string line_note(SourceLoc loc) {
  return loc.line > 0 ? " (line " + std::to_string(loc.line) + ")" : "";
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

// Axes may be written with a few digits ([0.7071, 0.7071, 0]); anything further from unit
// length is a typo, not rounding.
constexpr double kAxisNormTolerance = 1e-3;
// Universal-joint axes must be perpendicular to within rounding of the written digits.
constexpr double kPerpendicularTolerance = 1e-6;

// 1..3 for +x..+z, -1..-3 for -x..-z, 0 otherwise (see Model::dof_axis_code).
int axis_code(const Vec3& axis) {
  for (int k = 0; k < 3; ++k) {
    if (axis == Vec3::Unit(k)) return k + 1;
    if (axis == -Vec3::Unit(k)) return -(k + 1);
  }
  return 0;
}

class ModelCompiler {
 public:
  explicit ModelCompiler(const ModelSpec& spec) : spec_(spec) {}

  Model compile() {
    model_.name = spec_.name;
    model_.source_file = spec_.file;
    model_.gravity = spec_.gravity;
    compile_bodies();
    compile_root();
    compile_joints();
    compile_tree();
    for (int b = 0; b < model_.nbody(); ++b) model_.body_depth.push_back(depth_of(b));
    compile_muscles();
    return std::move(model_);
  }

 private:
  [[noreturn]] void fail(SourceLoc loc, const std::string& field,
                         const std::string& message) const {
    throw ModelError(spec_.file, loc, field, message);
  }
  template <class T>
  [[noreturn]] void fail(const Field<T>& f, const std::string& message) const {
    fail(f.loc, f.path, message);
  }

  Vec3 unit_axis(const Field<Vec3>& axis) const {
    const double norm = axis.value.norm();
    if (std::abs(norm - 1.0) > kAxisNormTolerance) {
      fail(axis, "must be a unit vector (its length is " + format_number(norm) + ")");
    }
    return axis.value / norm;
  }

  // Registers `name` in `seen`; a repeated name is an error at its second definition.
  void unique(std::map<std::string, SourceLoc>& seen, const Field<std::string>& name,
              const char* what) const {
    const auto [it, inserted] = seen.emplace(name.value, name.loc);
    if (!inserted) {
      fail(name, std::string("duplicate ") + what + " name " + echo(name.value) +
                     (it->second.line > 0
                          ? " (first defined at line " + std::to_string(it->second.line) + ")"
                          : ""));
    }
  }

  int body_ref(const Field<std::string>& name) const {
    const int id = model_.body_id(name.value);
    if (id < 0) {
      fail(name, "unknown body " + echo(name.value) + did_you_mean(name.value, model_.body_names));
    }
    return id;
  }

  void compile_bodies() {
    std::map<std::string, SourceLoc> seen;
    for (const BodySpec& b : spec_.bodies) {
      unique(seen, b.name, "body");
      model_.body_names.push_back(b.name.value);
      model_.body_mass.push_back(b.mass.value);

      EllipticCylinder shape;
      shape.r_x = b.r_x.value;
      shape.r_y = b.r_y.value;
      shape.h_z = b.h_z.value;
      shape.rotation = b.geometry_rotation.value;
      model_.body_geometry.push_back(shape);

      Vec3 com;
      std::optional<Vec3> distal;
      if (b.d1) {
        const Vec3 axis = unit_axis(b.long_axis);
        com = b.d1->value * axis;
        distal = (b.d1->value + b.d2->value) * axis;
      } else {
        com = b.com->value;
      }
      if (b.distal) distal = b.distal->value;
      model_.body_com.push_back(com);
      model_.body_distal.push_back(distal);
      model_.body_color.push_back(b.color);

      Mat3 inertia;
      std::string inertia_field = b.path + ".inertia";
      SourceLoc inertia_loc = b.loc;
      if (b.inertia) {
        inertia = b.inertia->value;
        inertia_loc = b.inertia->loc;
      } else {
        // Homogeneous elliptic cylinder about its centre, in shape axes, then in body axes.
        const double m = b.mass.value, rx = shape.r_x, ry = shape.r_y, h = shape.h_z;
        const Vec3 diagonal(m * (3 * ry * ry + h * h) / 12, m * (3 * rx * rx + h * h) / 12,
                            m * (rx * rx + ry * ry) / 4);
        inertia = shape.rotation * diagonal.asDiagonal() * shape.rotation.transpose();
        inertia_field = b.path + ".geometry";
      }
      check_inertia(inertia, inertia_loc, inertia_field);
      model_.body_inertia.push_back(inertia);
      add_principal_axes(inertia);
    }
    if (model_.body_names.empty()) fail(SourceLoc{}, "bodies", "the model has no bodies");
  }

  // inertia = A diag(d) A^T (Model::body_principal_axes, _moments, _identity).
  void add_principal_axes(const Mat3& inertia) {
    const bool diagonal = inertia(0, 1) == 0 && inertia(0, 2) == 0 && inertia(1, 2) == 0;
    if (diagonal) {
      model_.body_principal_axes.push_back(Mat3::Identity());
      model_.body_principal_moments.push_back(inertia.diagonal());
    } else {
      const Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia);
      model_.body_principal_axes.push_back(solver.eigenvectors());
      model_.body_principal_moments.push_back(solver.eigenvalues());
    }
    model_.body_principal_identity.push_back(diagonal);
  }

  void check_inertia(const Mat3& inertia, SourceLoc loc, const std::string& field) const {
    const Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia);
    const Vec3 moments = solver.eigenvalues();  // ascending
    if (!(moments[0] > 0)) {
      fail(loc, field,
           "inertia is not positive definite (principal moments " + format_number(moments[0]) +
               ", " + format_number(moments[1]) + ", " + format_number(moments[2]) + " kg m^2)");
    }
    // Triangle inequality of principal moments, with room for rounding of the written digits.
    if (moments[2] > (moments[0] + moments[1]) * (1 + 1e-9)) {
      fail(loc, field,
           "principal moments violate the triangle inequality (" + format_number(moments[2]) +
               " > " + format_number(moments[0]) + " + " + format_number(moments[1]) +
               " kg m^2): no rigid body has this inertia");
    }
  }

  void compile_root() {
    model_.root_body = body_ref(spec_.root_body);
    model_.root_mode = spec_.root_mode;
    model_.root_position = spec_.root_position;
    model_.root_rotation = spec_.root_rotation;
    if (spec_.root_mode == RootMode::free) {
      static const char* suffix[] = {"tx", "ty", "tz", "rx", "ry", "rz"};
      for (int i = 0; i < 6; ++i) {
        model_.root_dof_names.push_back(spec_.root_dof_names.empty()
                                            ? spec_.root_body.value + "_" + suffix[i]
                                            : spec_.root_dof_names[i].value);
      }
    }
  }

  void compile_joints() {
    std::map<std::string, SourceLoc> joint_seen, dof_seen;
    for (size_t i = 0; i < spec_.root_dof_names.size(); ++i) {
      unique(dof_seen, spec_.root_dof_names[i], "DoF");
    }
    // A free root's six DoFs come first: unbounded, no limit law.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(model_.root_dof_names.size()); ++i) {
      const std::string& name = model_.root_dof_names[i];
      dof_seen.emplace(name, SourceLoc{});
      model_.dof_names.push_back(name);
      model_.dof_joint.push_back(-1);
      model_.dof_axis.push_back(i < 3 ? Vec3::Unit(i) : Vec3::Unit(i - 3));
      model_.dof_axis_code.push_back(0);
      model_.dof_range_lower.push_back(-kInf);
      model_.dof_range_upper.push_back(kInf);
      model_.dof_limit_law.push_back("none");
      model_.dof_limit_k.push_back(0);
      model_.dof_limit_d.push_back(0);
      model_.dof_limit_lower.push_back(-kInf);
      model_.dof_limit_upper.push_back(kInf);
    }

    std::map<std::string, const LimitLawSpec*> laws;
    for (const auto& law : spec_.limit_laws) laws[law.name] = &law;

    std::vector<const JointSpec*> parent_joint(model_.nbody(), nullptr);
    for (const JointSpec& j : spec_.joints) {
      unique(joint_seen, j.name, "joint");
      const int parent = body_ref(j.parent);
      const int child = body_ref(j.child);
      if (parent == child)
        fail(j.child, "a joint cannot connect body '" + j.child.value + "' to itself");
      if (child == model_.root_body) {
        fail(j.child, "body '" + j.child.value +
                          "' is the root (see `root.body`) and cannot be the child of a joint");
      }
      if (parent_joint[child] != nullptr) {
        fail(j.child, "body '" + j.child.value + "' has two parents: joint '" +
                          parent_joint[child]->name.value + "'" +
                          line_note(parent_joint[child]->loc) + " and joint '" + j.name.value +
                          "'");
      }
      parent_joint[child] = &j;

      const int expected_dofs = j.type.value == JointType::revolute    ? 1
                                : j.type.value == JointType::universal ? 2
                                                                       : 0;
      if (static_cast<int>(j.dofs.size()) != expected_dofs) {
        fail(j.dofs_loc, j.path + ".dofs",
             "a " + std::string(to_string(j.type.value)) + " joint has " +
                 std::to_string(expected_dofs) + " DoF" + (expected_dofs == 1 ? "" : "s") +
                 ", got " + std::to_string(j.dofs.size()));
      }

      Vec3 location;
      if (j.location) {
        location = j.location->value;
      } else if (model_.body_distal[parent]) {
        location = *model_.body_distal[parent];
      } else {
        fail(j.loc, j.path + ".location",
             "missing: the parent body '" + j.parent.value +
                 "' has no distal point (it gives `com`, not `d1`/`d2`), so give `location`");
      }

      const int joint_id = model_.njoint();
      model_.joint_names.push_back(j.name.value);
      model_.joint_type.push_back(j.type.value);
      model_.joint_parent.push_back(parent);
      model_.joint_child.push_back(child);
      model_.joint_location.push_back(location);
      model_.joint_rotation.push_back(j.rotation);
      model_.joint_rotation_identity.push_back(j.rotation == Mat3::Identity());
      model_.joint_dofadr.push_back(model_.ndof());
      model_.joint_dofnum.push_back(expected_dofs);
      // A free root has one more position coordinate (quaternion) than velocities.
      model_.joint_qposadr.push_back(model_.ndof() + (model_.root_nv() > 0 ? 1 : 0));

      for (const DofSpec& d : j.dofs) {
        unique(dof_seen, d.name, "DoF");
        const Vec3 axis = unit_axis(d.axis);
        if (d.lower.value > d.upper.value) {
          fail(d.lower, "range lower bound exceeds upper bound");
        }
        const auto law = laws.find(d.limit_law.value);
        if (law == laws.end()) {
          fail(d.limit_law,
               "unknown limit law " + echo(d.limit_law.value) + " (define it in `limit_laws`)");
        }
        model_.dof_names.push_back(d.name.value);
        model_.dof_joint.push_back(joint_id);
        model_.dof_axis.push_back(axis);
        model_.dof_axis_code.push_back(axis_code(axis));
        model_.dof_range_lower.push_back(d.lower.value);
        model_.dof_range_upper.push_back(d.upper.value);
        model_.dof_limit_law.push_back(law->first);
        model_.dof_limit_k.push_back(law->second->k.value);
        model_.dof_limit_d.push_back(law->second->d.value);
        const bool zero = law->second->thresholds == LimitThresholds::zero;
        model_.dof_limit_lower.push_back(zero ? 0.0 : d.lower.value);
        model_.dof_limit_upper.push_back(zero ? 0.0 : d.upper.value);
      }
      if (j.type.value == JointType::universal) {
        const int a = model_.joint_dofadr.back();
        if (std::abs(model_.dof_axis[a].dot(model_.dof_axis[a + 1])) > kPerpendicularTolerance) {
          fail(j.dofs[1].axis, "the two axes of a universal joint must be perpendicular");
        }
      }
    }
    parent_joint_ = std::move(parent_joint);
  }

  // Every body but the root hangs from exactly one joint (checked above); here: no cycles and
  // nothing detached from the root. Then the traversal order, parents before children.
  void compile_tree() {
    const int n = model_.nbody();
    model_.body_parent.assign(n, -1);
    model_.body_joint.assign(n, -1);
    for (int j = 0; j < model_.njoint(); ++j) {
      model_.body_parent[model_.joint_child[j]] = model_.joint_parent[j];
      model_.body_joint[model_.joint_child[j]] = j;
    }
    for (int b = 0; b < n; ++b) {
      if (b == model_.root_body) continue;
      if (model_.body_joint[b] < 0) {
        const BodySpec& body = spec_.bodies[b];
        fail(body.name, "body '" + body.name.value +
                            "' is not connected to the root: no joint has it as child");
      }
      // Walk up; more than n steps means a cycle.
      int current = b, steps = 0;
      while (current != model_.root_body && current >= 0) {
        current = model_.body_parent[current];
        if (++steps > n) {
          const JointSpec& j = *parent_joint_[b];
          fail(j.parent, "joint '" + j.name.value +
                             "' closes a cycle in the kinematic tree (body '" +
                             model_.body_names[b] + "' is its own ancestor)");
        }
      }
      if (current < 0) {
        const JointSpec& j = *parent_joint_[b];
        fail(j.parent, "body '" + model_.body_names[b] + "' is not connected to the root");
      }
    }
    // Order joints by depth of their child body (stable: file order within one depth).
    std::vector<int> depth(n, 0);
    for (int b = 0; b < n; ++b)
      for (int c = b; c != model_.root_body; c = model_.body_parent[c]) ++depth[b];
    model_.joint_order.resize(model_.njoint());
    for (int j = 0; j < model_.njoint(); ++j) model_.joint_order[j] = j;
    std::stable_sort(model_.joint_order.begin(), model_.joint_order.end(), [&](int a, int b) {
      return depth[model_.joint_child[a]] < depth[model_.joint_child[b]];
    });

    // DoF tree (for the sparse factorization of the mass matrix): each DoF's parent is the
    // previous DoF of its joint, else the last DoF of the nearest ancestor joint that has any.
    model_.nv = model_.ndof();
    model_.nq = model_.nv + (model_.root_nv() > 0 ? 1 : 0);
    model_.dof_parent.assign(model_.nv, -1);
    for (int i = 1; i < model_.root_nv(); ++i) model_.dof_parent[i] = i - 1;
    const int root_last = model_.root_nv() - 1;
    for (int i = 0; i < model_.root_nv(); ++i) model_.dof_order.push_back(i);
    for (int j : model_.joint_order) {
      int ancestor_last = root_last;
      for (int b = model_.joint_parent[j]; b != model_.root_body; b = model_.body_parent[b]) {
        const int aj = model_.body_joint[b];
        if (model_.joint_dofnum[aj] > 0) {
          ancestor_last = model_.joint_dofadr[aj] + model_.joint_dofnum[aj] - 1;
          break;
        }
      }
      for (int k = 0; k < model_.joint_dofnum[j]; ++k) {
        const int dof = model_.joint_dofadr[j] + k;
        model_.dof_parent[dof] = k == 0 ? ancestor_last : dof - 1;
        model_.dof_order.push_back(dof);
      }
    }
  }

  // Bodies from `a` up to and including the common ancestor of `a` and `b`, then down to `b`.
  std::vector<int> chain(int a, int b) const {
    std::vector<int> up_a, up_b;
    for (int c = a; c >= 0; c = model_.body_parent[c]) up_a.push_back(c);
    for (int c = b; c >= 0; c = model_.body_parent[c]) up_b.push_back(c);
    while (up_a.size() > 1 && up_b.size() > 1 && up_a[up_a.size() - 2] == up_b[up_b.size() - 2]) {
      up_a.pop_back();
      up_b.pop_back();
    }
    std::vector<int> bodies = up_a;  // ends with the common ancestor
    for (size_t i = up_b.size() - 1; i-- > 0;) bodies.push_back(up_b[i]);
    return bodies;
  }

  MuscleParameters muscle_parameters(const MuscleSpec& m) const {
    std::map<std::string, double> value;
    for (const auto& [name, f] : *spec_.muscle_parameters) value[name] = f.value;
    for (const auto& [name, f] : m.overrides) value[name] = f.value;
    for (const auto& [name, f] : m.specific) value[name] = f.value;
    MuscleParameters p;
    for (const MuscleParameterInfo& info : kMuscleParameters) {
      p.*info.field = value.at(std::string(info.name));
    }
    const auto where = [&](const char* name) -> const Field<double>& {
      if (auto it = m.overrides.find(name); it != m.overrides.end()) return it->second;
      return spec_.muscle_parameters->at(name);
    };
    if (p.R_SE > 1) fail(where("R_SE"), "R_SE is a fraction and must not exceed 1");
    if (p.L_PEE0 >= 1 + p.dW_des) {
      fail(where("L_PEE0"),
           "L_PEE0 must be below 1 + dW_des (the PEE stiffness would be infinite)");
    }
    if (p.F_e <= 1) fail(where("F_e"), "F_e (eccentric force enhancement) must exceed 1");
    return p;
  }

  void compile_muscles() {
    if (spec_.muscles.empty()) return;
    if (!spec_.muscle_parameters) {
      fail(spec_.muscles_loc, "muscle_parameters", "missing: the model has muscles");
    }
    if (!spec_.activation) fail(spec_.muscles_loc, "activation", "missing: the model has muscles");
    model_.activation = *spec_.activation;

    std::map<std::string, SourceLoc> seen;
    for (const MuscleSpec& m : spec_.muscles) {
      unique(seen, m.name, "muscle");
      model_.muscle_names.push_back(m.name.value);
      model_.muscle_type.push_back(m.type);
      const MuscleParameters parameters = muscle_parameters(m);
      model_.muscle_params.push_back(parameters);
      model_.muscle_constants.push_back(mtu_constants(parameters));

      const int origin = body_ref(m.path.front().body);
      const int insertion = body_ref(m.path.back().body);
      if (origin == insertion) {
        fail(m.path.back().body, "origin and insertion are both on body '" +
                                     model_.body_names[origin] + "': the muscle crosses no joint");
      }
      const std::vector<int> bodies = chain(origin, insertion);
      model_.muscle_pathadr.push_back(static_cast<int>(model_.path_points.size()));
      model_.muscle_pathnum.push_back(static_cast<int>(m.path.size()));
      for (const PathPointSpec& p : m.path) {
        const int body = body_ref(p.body);
        if (std::find(bodies.begin(), bodies.end(), body) == bodies.end()) {
          fail(p.body, "body '" + p.body.value + "' is not on the chain from '" +
                           model_.body_names[origin] + "' to '" + model_.body_names[insertion] +
                           "' that the muscle spans");
        }
        PathPoint point;
        point.body = body;
        point.center = p.center.value;
        point.rotation = p.rotation;
        point.half_axes = p.half_axes.value;
        model_.path_points.push_back(point);
      }

      compile_fixed_segments(model_.muscle_pathadr.back(), model_.muscle_pathnum.back());

      // Joints crossed: those of every chain body except the common ancestor.
      const int top = *std::min_element(bodies.begin(), bodies.end(),
                                        [&](int a, int b) { return depth_of(a) < depth_of(b); });
      std::set<int> crossed;
      for (int b : bodies)
        if (b != top) crossed.insert(model_.body_joint[b]);
      std::vector<int> path_dofs;
      for (int j : crossed) {
        for (int k = 0; k < model_.joint_dofnum[j]; ++k)
          path_dofs.push_back(model_.joint_dofadr[j] + k);
      }
      std::sort(path_dofs.begin(), path_dofs.end());
      model_.muscle_dofadr.push_back(static_cast<int>(model_.muscle_dof.size()));
      model_.muscle_dofnum.push_back(static_cast<int>(path_dofs.size()));
      model_.muscle_dof.insert(model_.muscle_dof.end(), path_dofs.begin(), path_dofs.end());
      model_.muscle_spanadr.push_back(static_cast<int>(model_.span_dof.size()));
      model_.muscle_spannum.push_back(static_cast<int>(m.spans.size()));
      std::set<int> spanned;
      for (const auto& s : m.spans) {
        const int dof = model_.dof_id(s.value);
        if (dof < 0) {
          fail(s, "unknown DoF " + echo(s.value) + did_you_mean(s.value, model_.dof_names));
        }
        if (!spanned.insert(dof).second) fail(s, "DoF '" + s.value + "' is listed twice");
        if (!crossed.count(model_.dof_joint[dof])) {
          fail(s, "the path from '" + model_.body_names[origin] + "' to '" +
                      model_.body_names[insertion] + "' does not cross joint '" +
                      model_.joint_names[model_.dof_joint[dof]] + "' of DoF '" + s.value + "'");
        }
        model_.span_dof.push_back(dof);
      }
    }
  }

  // The segments of a path of fixed via points, with the DoFs between their bodies (the same
  // walk to the common ancestor as muscle_path.cpp does for paths with ellipses).
  void compile_fixed_segments(int first, int count) {
    model_.muscle_segadr.push_back(static_cast<int>(model_.segments.size()));
    const auto begin = model_.path_points.begin() + first;
    const bool fixed =
        std::all_of(begin, begin + count, [](const PathPoint& p) { return p.is_fixed(); });
    model_.muscle_fixed_path.push_back(fixed);
    double rigid_length = 0;
    int segments = 0;
    for (int i = first; fixed && i + 1 < first + count; ++i) {
      const PathPoint &start = model_.path_points[i], &end = model_.path_points[i + 1];
      if (start.body == end.body) {
        rigid_length += (end.center - start.center).norm();
        continue;
      }
      ++segments;
      PathSegment segment{start.body,
                          end.body,
                          start.center,
                          end.center,
                          static_cast<int>(model_.segment_dofs.size()),
                          0};
      int a = start.body, b = end.body;
      while (a != b) {
        const bool from_start = depth_of(a) >= depth_of(b);
        int& body = from_start ? a : b;
        const int joint = model_.body_joint[body];
        for (int k = 0; k < model_.joint_dofnum[joint]; ++k, ++segment.dof_count) {
          model_.segment_dofs.push_back({model_.joint_dofadr[joint] + k, !from_start});
        }
        body = model_.body_parent[body];
      }
      model_.segments.push_back(segment);
    }
    model_.muscle_segnum.push_back(segments);
    model_.muscle_rigid_length.push_back(rigid_length);
  }

  int depth_of(int body) const {
    int depth = 0;
    for (int c = body; c != model_.root_body; c = model_.body_parent[c]) ++depth;
    return depth;
  }

  const ModelSpec& spec_;
  Model model_;
  std::vector<const JointSpec*> parent_joint_;
};

}  // namespace

Model compile_model(const ModelSpec& spec) {
  return ModelCompiler(spec).compile();
}

Model load_model(const std::string& file) {
  return compile_model(parse_model_yaml(file));
}

std::string bundled_model_path() {
  namespace fs = std::filesystem;
  if (const char* dir = std::getenv("ALLMIN_MODEL_DIR"); dir != nullptr && *dir != '\0') {
    return (fs::path(dir) / "allmin.yaml").string();
  }
  for (const char* dir : {ALLMIN_SOURCE_MODEL_DIR, ALLMIN_INSTALL_MODEL_DIR}) {
    const fs::path candidate = fs::path(dir) / "allmin.yaml";
    if (*dir != '\0' && fs::exists(candidate)) return candidate.string();
  }
  return (fs::path(ALLMIN_INSTALL_MODEL_DIR) / "allmin.yaml").string();
}

}  // namespace allmin
