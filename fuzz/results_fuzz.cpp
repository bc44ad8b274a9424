// Fuzz target `results`: the input is a results folder of `allmin simulate`, as files
// (fuzz_support.hpp): the text before the first marker is ignored, then parts such as
// `==> results.csv <==` and `==> scene.json <==` become the folder's files. It is read as
// `allmin view` reads it (viewer/results_folder.hpp); a folder that reads is then turned into
// the viewer page against the bundled model (columns, sphere bodies, frames), as `allmin view`
// does, with a small frame limit.
#include "allmin/model_file/load_model.hpp"
#include "allmin/viewer/viewer_page.hpp"
#include "fuzz_support.hpp"
#include "viewer/results_folder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fuzz = allmin::fuzz;
  const auto dir = fuzz::fresh_scratch_dir();
  const auto folder = dir / "results";
  std::filesystem::create_directory(folder);
  const std::vector<fuzz::Part> parts = fuzz::split_parts(fuzz::as_text(data, size));
  for (size_t i = 1; i < parts.size(); ++i) fuzz::write_file(folder / parts[i].name, parts[i].text);
  fuzz::expect_clean_error([&] {
    allmin::read_results_folder(folder);
    allmin::ViewerOptions options;
    options.results = folder;
    options.out = dir / "view.html";
    // The bundled model: scene.json's model path is the simulate machine's, not ours.
    options.model = allmin::bundled_model_path();
    options.max_frames = 50;
    allmin::write_viewer(options);
  });
  return 0;
}
