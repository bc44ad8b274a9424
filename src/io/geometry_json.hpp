// Vectors, rotations and contact geometry as JSON, in the one form that scene.json
// (scenario/results_writer.cpp) and the viewer page (viewer/viewer_page.cpp) share.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "allmin/contact/contact.hpp"
#include "allmin/math/spatial.hpp"

namespace allmin {

inline std::vector<double> json_vec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

// Row-major.
inline std::vector<double> json_mat(const Mat3& m) {
  std::vector<double> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
  return out;
}

inline nlohmann::json plane_json(const ContactPlane& p) {
  return {{"name", p.name},
          {"point", json_vec(p.point)},
          {"normal", json_vec(p.normal)},
          {"frame", p.frame == PlaneFrame::vehicle ? "vehicle" : "world"}};
}

// `body` is the body's name (scene.json) or index (the viewer page).
inline nlohmann::json sphere_json(const ContactSphere& s, const nlohmann::json& body,
                                  const Vec3& radii) {
  return {{"name", s.name},
          {"body", body},
          {"center", json_vec(s.center)},
          {"radii", json_vec(radii)},
          {"rotation", json_mat(s.rotation)}};
}

}  // namespace allmin
