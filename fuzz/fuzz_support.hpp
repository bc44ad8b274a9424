// Helpers shared by the fuzz targets (fuzz/*_fuzz.cpp): a private scratch folder per process,
// written files, and inputs that carry several files.
//
// A multi-file input is the text of its first file, then any number of parts, each starting
// with a line `==> NAME <==` (as `head` prints several files): `NAME` is the part's file name
// in the scratch folder. Names other than plain file names (letters, digits, '.', '_', '-')
// are dropped, so an input never writes outside its folder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace allmin::fuzz {

// Clears the process's scratch folder (under $TMPDIR, /dev/shm when present) and returns it,
// so that no file of one input survives into the next.
std::filesystem::path fresh_scratch_dir();

// Writes `text` to `file` (binary: no line-ending translation). Aborts when it cannot: a
// target that silently fed nothing would look like a quiet loader.
void write_file(const std::filesystem::path& file, std::string_view text);

struct Part {
  std::string name;  // empty for the text before the first marker
  std::string_view text;
};
std::vector<Part> split_parts(std::string_view input);

inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Catches what a loader may throw for bad input (ModelError, InputError, std::runtime_error
// and their kin are std::exception); anything else escapes and is a finding.
template <class F>
void expect_clean_error(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const std::exception&) {
  }
}

}  // namespace allmin::fuzz
