// `allmin muscles [--q ...] [--qd ...] [--json]`: every MTU's length, lengthening velocity, rest
// length and moment arms dL/dq (muscles/muscle_path.hpp) in one posture of the model.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <Eigen/Geometry>

#include "allmin/io/csv.hpp"
#include "allmin/model/data.hpp"
#include "allmin/model_file/edit_distance.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {

std::string name_hint(std::string_view name, const std::vector<std::string>& names) {
  auto lower = [](std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  auto did_you_mean = [](const std::vector<std::string>& options) {
    std::string text = " (did you mean ";
    for (size_t i = 0; i < options.size(); ++i)
      text += (i == 0 ? "'" : i + 1 == options.size() ? "' or '" : "', '") + options[i];
    return text + "'?)";
  };
  // An abbreviation: the names that start with it.
  std::vector<std::string> starting;
  for (const auto& candidate : names)
    if (!name.empty() && lower(candidate).starts_with(lower(name))) starting.push_back(candidate);
  if (!starting.empty() && starting.size() <= 4) return did_you_mean(starting);
  // A typo: the nearest names, at most one edit away for short names, two for longer ones.
  // The same family first (edit_distance.hpp: LSF_r -> LSF rather than SF_r).
  const std::vector<std::string> nearest = nearest_names(name, names, name.size() <= 3 ? 1 : 2);
  if (!nearest.empty() && nearest.size() <= 4) return did_you_mean(nearest);
  // Part of a name: the names that contain it.
  std::vector<std::string> containing;
  if (name.size() >= 2) {
    for (const auto& candidate : names)
      if (lower(candidate).find(lower(name)) != std::string::npos) containing.push_back(candidate);
  }
  if (!containing.empty() && containing.size() <= 4) return did_you_mean(containing);
  std::string list;
  for (const auto& candidate : names) list += (list.empty() ? "" : ", ") + candidate;
  return " (valid names: " + list + ")";
}

namespace {

using nlohmann::ordered_json;

constexpr double kDeg = 180.0 / std::numbers::pi;

// The comma-separated items of an option, trimmed (the CSV rules of io/csv.hpp).
std::vector<std::string_view> split_commas(std::string_view s) {
  std::vector<CsvField> fields;
  split_csv_line(s, fields);
  std::vector<std::string_view> items;
  for (const CsvField& f : fields) items.push_back(f.text);
  return items;
}

double parse_value(std::string_view text, const std::string& option, const std::string& what) {
  std::string_view digits = text;
  if (digits.size() > 1 && digits.front() == '+' && digits[1] != '-') digits.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() ||
      !std::isfinite(value)) {
    throw std::runtime_error(option + ": " + what + ": '" + std::string(text) +
                             "' is not a finite number");
  }
  return value;
}

// Values in degrees (or deg/s) per DoF from "dof=value,..." or a plain list in model order. A
// plain list has `root_entries` + (number of joint DoFs) entries, i.e. nq for positions and nv
// for velocities, whose leading free-root entries are ignored, or only the joint DoFs.
struct Setting {
  std::vector<double> value;  // per DoF (nv), degrees or deg/s
  std::vector<char> given;    // per DoF
};

Setting parse_setting(const Model& model, const std::string& text, const std::string& option,
                      int root_entries, const char* unit) {
  const int nv = model.nv, root_nv = model.root_nv();
  Setting s{std::vector<double>(nv, 0.0), std::vector<char>(nv, 0)};
  if (trim(text).empty()) return s;
  const std::vector<std::string_view> items = split_commas(text);
  const auto named = std::count_if(items.begin(), items.end(), [](std::string_view item) {
    return item.find('=') != std::string_view::npos;
  });
  std::string root_note;
  if (model.root_mode == RootMode::free) {
    root_note = "the root '" + model.body_names[model.root_body] + "' is free, and its " +
                (root_entries == root_nv
                     ? "velocity cannot be set here: it stays at rest (a rigid motion of the "
                       "whole body changes no MTU length)"
                     : "position and orientation cannot be set here: it stays at its model pose");
  }

  if (named == 0) {
    // A plain list in model order: every position coordinate (a free root's too) or only the
    // joint DoFs.
    const int joint_dofs = nv - root_nv;
    const int full = joint_dofs + root_entries;
    const int n = static_cast<int>(items.size());
    if (n != full && n != joint_dofs) {
      std::string names;
      for (int d = root_nv; d < nv; ++d) names += (names.empty() ? "" : ", ") + model.dof_names[d];
      std::string expected = std::to_string(full);
      if (root_nv > 0) {
        expected += " (" + std::to_string(root_entries) + " root entries, ignored, then the " +
                    std::to_string(joint_dofs) + " joint DoFs) or " + std::to_string(joint_dofs);
      }
      throw std::runtime_error(option + ": got " + std::to_string(n) + " number" +
                               (n == 1 ? "" : "s") + ", expected " + expected + " in " + unit +
                               " in model order: " + names +
                               " (or give them by name: dof=value,...)");
    }
    const int skip = n - joint_dofs;
    if (skip > 0) {
      std::cerr << "allmin: warning: " << option << ": the first " << skip
                << " entries (the free root's coordinates) are ignored: " << root_note << '\n';
    }
    for (int i = 0; i < skip; ++i) parse_value(items[i], option, "entry " + std::to_string(i + 1));
    for (int d = root_nv; d < nv; ++d) {
      const int i = skip + d - root_nv;
      s.value[d] = parse_value(items[i], option, model.dof_names[d]);
      s.given[d] = 1;
    }
    return s;
  }
  if (named != static_cast<long>(items.size())) {
    throw std::runtime_error(option +
                             ": mixes 'dof=value' entries and plain numbers; give "
                             "either all DoFs by name or a plain list of all values");
  }
  std::vector<std::string> joint_dof_names(model.dof_names.begin() + root_nv,
                                           model.dof_names.end());
  for (std::string_view item : items) {
    const size_t eq = item.find('=');
    const std::string name(trim(item.substr(0, eq)));
    const std::string_view value = trim(item.substr(eq + 1));
    if (name.empty()) {
      throw std::runtime_error(option + ": '" + std::string(item) + "' names no DoF");
    }
    const int d = model.dof_id(name);
    if (d < 0) {
      throw std::runtime_error(option + ": unknown DoF '" + name + "' in model '" + model.name +
                               "'" + name_hint(name, joint_dof_names));
    }
    if (d < root_nv) {
      throw std::runtime_error(option + ": '" + name + "' is a coordinate of the free root; " +
                               root_note + " (only joint DoFs can be set)");
    }
    if (s.given[d]) throw std::runtime_error(option + ": DoF '" + name + "' is given twice");
    s.value[d] = parse_value(value, option, name);
    s.given[d] = 1;
  }
  return s;
}

struct Posture {
  Eigen::VectorXd q, qd;  // nq, nv; SI (rad, rad/s)
  std::vector<double> q_deg, qd_deg;
};

Posture make_posture(const Model& model, const MusclesOptions& options) {
  const int root_nv = model.root_nv();
  const Setting q = parse_setting(model, options.q, "--q", model.nq - model.nv + root_nv, "deg");
  const Setting qd = parse_setting(model, options.qd, "--qd", root_nv, "deg/s");

  Posture p{model.neutral_q(), Eigen::VectorXd::Zero(model.nv), q.value, qd.value};
  for (int d = root_nv; d < model.nv; ++d) {
    const int j = model.dof_joint[d];
    p.q[model.joint_qposadr[j] + (d - model.joint_dofadr[j])] = q.value[d] / kDeg;
    p.qd[d] = qd.value[d] / kDeg;
    const double lo = model.dof_range_lower[d] * kDeg, hi = model.dof_range_upper[d] * kDeg;
    const double tolerance = 1e-9 * std::max(1.0, std::abs(q.value[d]));
    if (q.given[d] && (q.value[d] < lo - tolerance || q.value[d] > hi + tolerance)) {
      std::fprintf(stderr, "allmin: warning: --q: %s = %g deg is outside its range [%g, %g] deg\n",
                   model.dof_names[d].c_str(), q.value[d], lo, hi);
    }
  }
  return p;
}

void print_text(const Model& model, const Posture& p, const Data& data) {
  std::printf("model '%s' (%s)\n", model.name.c_str(), model.source_file.c_str());
  std::string posture, rates;
  for (int d = model.root_nv(); d < model.nv; ++d) {
    char item[160];
    if (p.q_deg[d] != 0) {
      std::snprintf(item, sizeof item, "%s%s = %g", posture.empty() ? "" : ", ",
                    model.dof_names[d].c_str(), p.q_deg[d]);
      posture += item;
    }
    if (p.qd_deg[d] != 0) {
      std::snprintf(item, sizeof item, "%s%s = %g", rates.empty() ? "" : ", ",
                    model.dof_names[d].c_str(), p.qd_deg[d]);
      rates += item;
    }
  }
  std::printf("  q [deg]: %s\n", posture.empty() ? "neutral (all DoFs 0)" : posture.c_str());
  std::printf("  qd [deg/s]: %s\n", rates.empty() ? "at rest (all 0)" : rates.c_str());
  if (model.root_mode == RootMode::free) {
    std::printf("  root '%s' is free: at its model pose and at rest (not settable here)\n",
                model.body_names[model.root_body].c_str());
  }
  std::printf("\n");

  int name_width = 3, dof_width = 3;
  for (int m = 0; m < model.nmuscle(); ++m)
    name_width = std::max(name_width, static_cast<int>(model.muscle_names[m].size()));
  for (int d : model.muscle_dof)
    dof_width = std::max(dof_width, static_cast<int>(model.dof_names[d].size()));
  std::printf("%-4s %-*s %11s %12s %13s   %s\n", "#", name_width, "MTU", "L_MTU [m]", "dL/dt [m/s]",
              "rest len [m]", "moment arms dL/dq [m/rad]");
  for (int m = 0; m < model.nmuscle(); ++m) {
    const MuscleParameters& par = model.muscle_params[m];
    std::printf("%-4d %-*s %11.6f %12.6f %13.6f  ", m, name_width, model.muscle_names[m].c_str(),
                data.muscle_length[m], data.muscle_velocity[m], par.l_CEopt + par.l_SEE0);
    for (int k = model.muscle_dofadr[m]; k < model.muscle_dofadr[m] + model.muscle_dofnum[m]; ++k) {
      const int d = model.muscle_dof[k];
      std::printf(" %-*s %+9.6f", dof_width, model.dof_names[d].c_str(),
                  data.muscle_moment_arm(m, d));
    }
    std::printf("\n");
  }
  std::printf("\nrest len = l_CEopt + l_SEE0; dL/dq > 0: the MTU lengthens as the DoF grows\n");
}

ordered_json to_json(const Model& model, const Posture& p, const Data& data) {
  ordered_json out;
  out["model"] = model.name;
  out["file"] = model.source_file;
  ordered_json q = ordered_json::object(), qd = ordered_json::object();
  for (int d = model.root_nv(); d < model.nv; ++d) {
    q[model.dof_names[d]] = p.q_deg[d];
    qd[model.dof_names[d]] = p.qd_deg[d];
  }
  out["q_deg"] = q;
  out["qd_deg_per_s"] = qd;
  ordered_json muscles = ordered_json::array();
  for (int m = 0; m < model.nmuscle(); ++m) {
    const MuscleParameters& par = model.muscle_params[m];
    ordered_json arms = ordered_json::object();
    for (int k = model.muscle_dofadr[m]; k < model.muscle_dofadr[m] + model.muscle_dofnum[m]; ++k) {
      const int d = model.muscle_dof[k];
      arms[model.dof_names[d]] = data.muscle_moment_arm(m, d);
    }
    ordered_json entry;
    entry["name"] = model.muscle_names[m];
    entry["length"] = data.muscle_length[m];
    entry["velocity"] = data.muscle_velocity[m];
    entry["rest_length"] = par.l_CEopt + par.l_SEE0;
    entry["moment_arms"] = arms;
    muscles.push_back(entry);
  }
  out["muscles"] = muscles;
  return out;
}

}  // namespace

int run_muscles(const MusclesOptions& options) {
  const std::string file = options.model.empty() ? bundled_model_path() : options.model;
  const Model model = load_model(file);
  const Posture posture = make_posture(model, options);

  Data data(model);
  kinematics_position(model, data, posture.q);
  muscle_paths(model, data);
  muscle_velocities(model, data, posture.qd);

  if (options.json) {
    std::cout << to_json(model, posture, data).dump(2) << '\n';
  } else {
    print_text(model, posture, data);
  }
  return 0;
}

}  // namespace allmin::cli
