// Random kinematic trees, written as model files so that tests also exercise the loader:
// mixed revolute / universal / fixed joints with random axes, placements and explicit random
// inertias (positive definite, triangle inequality), optionally on a free root.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <sstream>
#include <string>

#include "allmin/model_file/load_model.hpp"
#include "test_files.hpp"

namespace allmin::test {

struct RandomTreeOptions {
  int bodies = 8;
  bool free_root = false;
  bool allow_fixed = true;
  bool chain = false;          // each body's parent is the one before it (an unbranched chain)
  bool revolute_only = false;  // one DoF per joint
};

inline std::string random_tree_yaml(std::mt19937& rng, const RandomTreeOptions& options) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 1.5);
  const auto unit = [&] {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(u(rng), u(rng), u(rng));
    while (v.norm() < 0.2);
    return Eigen::Vector3d(v.normalized());
  };
  const auto vec = [](const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return s.str();
  };
  std::ostringstream y;
  y.precision(17);
  y << "format: allmin-model/1\nname: random_tree\n"
       "units: {length: m, mass: kg, time: s, force: N, angle: rad}\n"
       "gravity: [0.3, -0.2, -9.81]\n"
       "root: {body: b0, mode: "
    << (options.free_root ? "free" : "fixed")
    << ", position: " << vec(Eigen::Vector3d(u(rng), u(rng), 1))
    << ", rpy: " << vec(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.5) << "}\n"
    << "limit_laws:\n  range_of_motion: {k: 100, d: 0.001, thresholds: range}\nbodies:\n";
  for (int b = 0; b < options.bodies; ++b) {
    // Principal moments a <= b <= c with c < a + b, rotated randomly.
    const double m = pos(rng) * 3;
    Eigen::Vector3d moments(pos(rng), pos(rng), pos(rng));
    moments *= 0.05;
    std::sort(moments.data(), moments.data() + 3);
    moments.z() = std::min(moments.z(), 0.95 * (moments.x() + moments.y()));
    const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Eigen::Matrix3d I = R * moments.asDiagonal() * R.transpose();
    y << "  - name: b" << b << "\n    mass: " << m
      << "\n    geometry: {type: elliptic_cylinder, r_x: 0.05, r_y: 0.05, h_z: 0.3}\n"
      << "    com: " << vec(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.2) << "\n"
      << "    inertia: {Ixx: " << I(0, 0) << ", Iyy: " << I(1, 1) << ", Izz: " << I(2, 2)
      << ", Ixy: " << I(0, 1) << ", Ixz: " << I(0, 2) << ", Iyz: " << I(1, 2) << "}\n";
  }
  y << "joints:\n";
  std::uniform_int_distribution<int> type(0, options.allow_fixed ? 4 : 3);
  for (int b = 1; b < options.bodies; ++b) {
    const int parent = std::uniform_int_distribution<int>(0, b - 1)(rng);
    const int t = options.revolute_only ? 0 : type(rng);  // 0-1 revolute, 2-3 universal, 4 fixed
    y << "  - name: j" << b << "\n    parent: b" << (options.chain ? b - 1 : parent)
      << "\n    child: b" << b
      << "\n    location: " << vec(Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.3)
      << "\n    rpy: " << vec(Eigen::Vector3d(u(rng), u(rng), u(rng))) << "\n";
    if (t <= 1) {
      y << "    type: revolute\n    dofs:\n      - {name: q" << b << ", axis: " << vec(unit())
        << ", range: [-2, 2]}\n";
    } else if (t <= 3) {
      const Eigen::Vector3d a1 = unit();
      const Eigen::Vector3d a2 = a1.cross(unit()).normalized();
      y << "    type: universal\n    dofs:\n      - {name: q" << b << "a, axis: " << vec(a1)
        << ", range: [-2, 2]}\n      - {name: q" << b << "b, axis: " << vec(a2)
        << ", range: [-1.5, 1.5]}\n";
    } else {
      y << "    type: fixed\n";
    }
  }
  return y.str();
}

// A random state within the DoF ranges: q (nq), qd (nv).
inline void random_state(const Model& model, std::mt19937& rng, Eigen::VectorXd& q,
                         Eigen::VectorXd& qd, double speed = 2.0) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  q.resize(model.nq);
  qd.resize(model.nv);
  const int offset = model.nq - model.nv;
  if (model.root_mode == RootMode::free) {
    q.head<3>() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::Quaterniond r = Eigen::Quaterniond::UnitRandom();
    q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  }
  for (int d = model.root_nv(); d < model.nv; ++d) {
    q[d + offset] =
        model.dof_range_lower[d] + u(rng) * (model.dof_range_upper[d] - model.dof_range_lower[d]);
  }
  for (int d = 0; d < model.nv; ++d) qd[d] = speed * (2 * u(rng) - 1);
}

}  // namespace allmin::test
