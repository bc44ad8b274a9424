#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace allmin::fuzz {

namespace fs = std::filesystem;

fs::path fresh_scratch_dir() {
  static const fs::path dir = [] {
    std::error_code ec;
    const char* tmp = std::getenv("TMPDIR");
    fs::path base = tmp && *tmp ? fs::path(tmp) : fs::path("/tmp");
    if (!tmp && fs::is_directory("/dev/shm", ec)) base = "/dev/shm";  // no disk writes
    return base / ("allmin-fuzz-" + std::to_string(static_cast<long>(::getpid())));
  }();
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "fuzz: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
    std::abort();
  }
  return dir;
}

void write_file(const fs::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
    std::abort();
  }
}

namespace {

bool plain_file_name(std::string_view name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

}  // namespace

std::vector<Part> split_parts(std::string_view input) {
  constexpr std::string_view open = "==> ", close = " <==";
  std::vector<Part> parts;
  std::string name;
  size_t start = 0, pos = 0;
  while (pos <= input.size()) {
    const size_t end = std::min(input.find('\n', pos), input.size());
    const std::string_view line = input.substr(pos, end - pos);
    if (line.starts_with(open) && line.ends_with(close) &&
        line.size() >= open.size() + close.size()) {
      parts.push_back({name, input.substr(start, pos - start)});
      name = std::string(line.substr(open.size(), line.size() - open.size() - close.size()));
      start = std::min(end + 1, input.size());
    }
    if (end == input.size()) break;
    pos = end + 1;
  }
  parts.push_back({name, input.substr(start)});
  std::vector<Part> kept;
  for (Part& p : parts)
    if (p.name.empty() || plain_file_name(p.name)) kept.push_back(std::move(p));
  return kept;
}

}  // namespace allmin::fuzz
