// Fuzz target `model`: the input is a model file (allmin-model/1 YAML), loaded as `allmin` loads
// one (parse -> ModelSpec -> compile -> Model). A model that compiles is then put in its neutral
// posture and its muscle paths are resolved: a model the compiler accepts must give finite
// body poses and MTU lengths there (else it was accepted wrongly).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "allmin/model/data.hpp"
#include "allmin/model_file/load_model.hpp"
#include "allmin/multibody/kinematics.hpp"
#include "allmin/muscles/muscle_path.hpp"
#include "fuzz_support.hpp"

namespace {

void check_neutral_posture(const allmin::Model& model) {
  allmin::Data data(model);
  kinematics_position(model, data, model.neutral_q());
  muscle_paths(model, data);
  for (int b = 0; b < model.nbody(); ++b) {
    if (!data.body_pose[b].p.allFinite() || !data.body_pose[b].R.allFinite()) {
      std::fprintf(stderr, "fuzz model: accepted, but body %d has a non-finite pose\n", b);
      std::abort();
    }
  }
  if (!data.muscle_length.allFinite() || !data.muscle_moment_arm.allFinite()) {
    std::fprintf(stderr, "fuzz model: accepted, but an MTU length or moment arm is not finite\n");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto file = allmin::fuzz::fresh_scratch_dir() / "model.yaml";
  allmin::fuzz::write_file(file, allmin::fuzz::as_text(data, size));
  allmin::fuzz::expect_clean_error([&] { check_neutral_posture(allmin::load_model(file)); });
  return 0;
}
