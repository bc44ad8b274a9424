// Shared fixture of the benchmarks: the bundled model and a fixed set of random states that
// every benchmark cycles through (so no benchmark times one lucky state).
#pragma once

#include <random>
#include <vector>

#include "allmin/model_file/load_model.hpp"
#include "random_models.hpp"

namespace allmin::bench {

struct States {
  std::vector<Eigen::VectorXd> q, qd, tau;
};

inline const Model& bundled_model() {
  static const Model model = load_model(bundled_model_path());
  return model;
}

inline const States& bundled_states() {
  static const States states = [] {
    States s;
    std::mt19937 rng(42);
    for (int i = 0; i < 64; ++i) {
      Eigen::VectorXd q, qd;
      test::random_state(bundled_model(), rng, q, qd);
      s.q.push_back(q);
      s.qd.push_back(qd);
      s.tau.push_back(Eigen::VectorXd::Random(bundled_model().nv) * 50);
    }
    return s;
  }();
  return states;
}

}  // namespace allmin::bench
