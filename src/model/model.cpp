#include "allmin/model/model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

namespace allmin {
namespace {

int find_name(const std::vector<std::string>& names, std::string_view name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

std::string_view to_string(JointType type) {
  switch (type) {
    case JointType::revolute:
      return "revolute";
    case JointType::universal:
      return "universal";
    case JointType::fixed:
      return "fixed";
  }
  return "?";
}

std::string_view to_string(RootMode mode) {
  switch (mode) {
    case RootMode::fixed:
      return "fixed";
    case RootMode::prescribed:
      return "prescribed";
    case RootMode::free:
      return "free";
  }
  return "?";
}

std::string_view to_string(LimitThresholds thresholds) {
  return thresholds == LimitThresholds::range ? "range" : "zero";
}

std::string_view to_string(RhoModel model) {
  return model == RhoModel::hatze_1977 ? "hatze_1977" : "rockenfeller_guenther_2018";
}

double Model::total_mass() const {
  return std::accumulate(body_mass.begin(), body_mass.end(), 0.0);
}

Eigen::VectorXd Model::neutral_q() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq);
  if (root_mode == RootMode::free) {
    q.head<3>() = root_position;
    const Eigen::Quaterniond r(root_rotation);
    q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  }
  return q;
}

int Model::body_id(std::string_view object_name) const {
  return find_name(body_names, object_name);
}
int Model::joint_id(std::string_view object_name) const {
  return find_name(joint_names, object_name);
}
int Model::dof_id(std::string_view object_name) const {
  return find_name(dof_names, object_name);
}
int Model::muscle_id(std::string_view object_name) const {
  return find_name(muscle_names, object_name);
}

}  // namespace allmin
