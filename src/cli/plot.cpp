// `allmin plot ...`: PNG figures with Debian's matplotlib. The work is done by the Python module
// allmin.plot (python/allmin/plot.py); this command replaces itself with the interpreter the
// module was built for, found at configure time, with PYTHONPATH set to the built module:
//   ALLMIN_PYTHON_EXECUTABLE -m allmin.plot --prog "allmin plot" ARGS...
// Its output and exit status are the module's.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace allmin::cli {

int run_plot(const std::vector<std::string>& args) {
#if defined(ALLMIN_PYTHON_EXECUTABLE) && defined(ALLMIN_PYTHON_DIR)
  const std::string python = ALLMIN_PYTHON_EXECUTABLE;
  const std::string module_dir = ALLMIN_PYTHON_DIR;
  if (::access(python.c_str(), X_OK) != 0) {
    throw std::runtime_error(
        "plot: the Python interpreter " + python +
        " (found when allmin was configured) cannot be run: " + std::strerror(errno));
  }
  const std::filesystem::path script = std::filesystem::path(module_dir) / "allmin" / "plot.py";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(script, ec)) {
    throw std::runtime_error("plot: the Python module is not built (" + script.string() +
                             " is missing; build the target allmin_python)");
  }
  std::string path = module_dir;
  if (const char* old = std::getenv("PYTHONPATH"); old != nullptr && *old != '\0') {
    path += ':';
    path += old;
  }
  ::setenv("PYTHONPATH", path.c_str(), 1);

  std::vector<std::string> words = {python, "-m", "allmin.plot", "--prog", "allmin plot"};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::cout.flush();
  ::execv(python.c_str(), argv.data());
  throw std::runtime_error("plot: cannot run " + python + ": " + std::strerror(errno));
#else
  (void)args;
  throw std::runtime_error(
      "plot: this build has no Python module (configured with -DALLMIN_PYTHON=OFF); "
      "reconfigure with -DALLMIN_PYTHON=ON");
#endif
}

}  // namespace allmin::cli
