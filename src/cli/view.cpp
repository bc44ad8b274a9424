// `allmin view RESULTS [-o view.html]`: the results folder as one offline HTML page.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "allmin/viewer/viewer_page.hpp"
#include "cli/commands.hpp"

namespace allmin::cli {

int run_view(const ViewOptions& options) {
  ViewerOptions viewer;
  viewer.results = options.results;
  viewer.out = options.out;
  viewer.model = options.model;
  viewer.max_frames = options.max_frames;
  const ViewerReport report = write_viewer(viewer);
  std::cout << "viewer: " << std::filesystem::absolute(report.file).lexically_normal().string()
            << " (" << report.frames << " frames";
  if (report.stride > 1)
    std::cout << ", 1 in " << report.stride << " of " << report.rows << " rows";
  std::cout << ", " << std::fixed << std::setprecision(1) << static_cast<double>(report.bytes) / 1e6
            << " MB; open it in any browser, no network needed)\n";
  return 0;
}

}  // namespace allmin::cli
