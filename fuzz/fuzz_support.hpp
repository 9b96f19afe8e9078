// Helpers for the fuzz targets' entry functions (LLVMFuzzerTestOneInput).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"

namespace perspecta::fuzz {

// The input written to <tmp>/perspecta-fuzz-<pid>/<name> (the readers take paths), one
// folder per process so that parallel fuzzing jobs do not share files.
inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  struct Folder {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("perspecta-fuzz-" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static Folder folder;
  const std::filesystem::path f = folder.path / name;
  std::ofstream out(f, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return f;
}

// Runs `parse`. InvalidInput is the clean answer to bad input, if its message is UTF-8 and
// names `must_name` (the file); a message breaking either rule aborts, as does every other
// exception (it escapes: libFuzzer reports it as a crash).
template <class F>
void expect_clean(F&& parse, const std::string& must_name) {
  try {
    parse();
  } catch (const InvalidInput& e) {
    const std::string msg = e.what();
    if (invalid_utf8_at(msg)) {
      std::fprintf(stderr, "finding: the error message is not UTF-8: %s\n", quoted_text(msg, 400).c_str());
      std::abort();
    }
    if (!must_name.empty() && msg.find(must_name) == std::string::npos) {
      std::fprintf(stderr, "finding: the error message does not name %s: %s\n", must_name.c_str(), msg.c_str());
      std::abort();
    }
  }
}

// For libraries below the SDK (formats/: MCAP, CDR, rosbag2), whose documented error types are
// standard exceptions: `Errors...` are the clean answers, held to the same rules as InvalidInput
// above (UTF-8, and naming `must_name` when it is not empty). Anything else escapes: a finding.
template <class... Errors, class F>
void expect_clean_as(F&& parse, const std::string& must_name) {
  try {
    parse();
  } catch (const std::exception& e) {
    if (!(... || (dynamic_cast<const Errors*>(&e) != nullptr))) throw;
    const std::string msg = e.what();
    if (invalid_utf8_at(msg)) {
      std::fprintf(stderr, "finding: the error message is not UTF-8: %s\n", quoted_text(msg, 400).c_str());
      std::abort();
    }
    if (!must_name.empty() && msg.find(must_name) == std::string::npos) {
      std::fprintf(stderr, "finding: the error message does not name %s: %s\n", must_name.c_str(), msg.c_str());
      std::abort();
    }
  }
}

// Two readers behind one target: the first input byte chooses (even: `read_a` of a file
// named `name_a`, odd: `read_b`), the rest of the input is the file.
template <class A, class B>
void either(const std::uint8_t* data, std::size_t size, const std::string& name_a, A read_a, const std::string& name_b,
            B read_b) {
  if (size == 0) return;
  const bool first = data[0] % 2 == 0;
  const std::filesystem::path f = input_file(data + 1, size - 1, first ? name_a : name_b);
  if (first)
    expect_clean([&] { read_a(f); }, f.string());
  else
    expect_clean([&] { read_b(f); }, f.string());
}

}  // namespace perspecta::fuzz
