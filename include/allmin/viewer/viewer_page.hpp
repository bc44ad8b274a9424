// `allmin view`: one self-contained HTML page of a results folder. The page carries three.js
// and the viewer script (bundled by esbuild at build time, viewer/) and the motion itself:
// body poses, the path points that move on their bodies (deflection ellipses), muscle
// activities and forces and joint angles per frame, as base64 float32 arrays. Opens from
// file:// with no network.
#pragma once

#include <string>

namespace allmin {

struct ViewerOptions {
  std::string results;     // results folder of `allmin simulate`
  std::string out;         // HTML file; empty: <results>/view.html
  std::string model;       // model file; empty: the one scene.json names
  long max_frames = 6000;  // longer results are decimated to at most this many frames
  std::string assets_dir;  // holds allmin-viewer.js and viewer.html; empty: the build's
};

struct ViewerReport {
  std::string file;
  long rows = 0, frames = 0, stride = 1;
  size_t bytes = 0;
};

// Throws InputError for a bad results folder, ModelError for a bad model, std::runtime_error
// otherwise.
ViewerReport write_viewer(const ViewerOptions& options);

// The folder of the viewer's assets: $ALLMIN_VIEWER_DIR, else the build's.
std::string default_viewer_assets_dir();

}  // namespace allmin
