#pragma once
// File-system side of the outputs: the run directory (never overwrite a previous run unless
// asked) and atomic writes (temporary name, then rename), so a crash never leaves a truncated
// summary or snapshot.
#include <filesystem>
#include <fstream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace wheelsoil {

// Creates `dir` if needed. If it already holds the outputs of a run (summary.json, history.csv
// or probes.csv) and `overwrite` is false, throws OutputDirectoryInUse; with `overwrite` those
// files are removed first.
void prepare_run_directory(const std::filesystem::path& dir, bool overwrite);

struct OutputDirectoryInUse : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file written atomically as it is made: the bytes go to `path`.tmp, and commit() flushes it
// and renames it over `path`. A writer destroyed before commit() (an exception while the file was
// being made) removes the temporary file: `path` stays as it was. Errors throw
// std::runtime_error naming the file.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();
  void write(std::string_view bytes);
  void commit();

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically: `path`.tmp, flushed, then renamed over `path`.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);
// The same for a text in pieces: the file is the pieces one after the other.
void write_file_atomically(const std::filesystem::path& path,
                           std::span<const std::string_view> pieces);

}  // namespace wheelsoil
