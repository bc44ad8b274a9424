// The `allmin` command's subcommands; each returns the process exit status.
#pragma once

#include <string>

namespace allmin::cli {

struct InfoOptions {
  std::string model;  // empty: the bundled model
  bool json = false;
};
int run_info(const InfoOptions& options);

}  // namespace allmin::cli
