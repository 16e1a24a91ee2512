#include "output/output_files.hpp"

#include <fstream>
#include <system_error>

namespace wheelsoil {

namespace {
// Files whose presence marks a directory as holding a previous run.
constexpr const char* kRunMarkers[] = {"summary.json", "history.csv", "probes.csv", "contacts.csv"};
}  // namespace

void prepare_run_directory(const std::filesystem::path& dir, bool overwrite) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw OutputDirectoryInUse(dir.string() + " exists and is not a directory");
  for (const char* marker : kRunMarkers) {
    if (!fs::exists(dir / marker)) continue;
    if (!overwrite)
      throw OutputDirectoryInUse(dir.string() + " holds a previous run (" + marker +
                                 "); choose another directory with -o DIR or pass --overwrite");
  }
  if (overwrite && fs::exists(dir)) {
    // Remove what a previous run wrote; other files of the user stay.
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      const bool run_file = name == "summary.json" || name == "history.csv" || name == "probes.csv" ||
                            name == "contacts.csv" || name == "fields.pvd" || name == "report.html" ||
                            name == "fields" || name == "figures";
      if (run_file) fs::remove_all(entry.path(), ec);
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputDirectoryInUse("cannot create the output directory " + dir.string() + ": " + ec.message());
}

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::string_view whole = text;
  write_file_atomically(path, std::span<const std::string_view>(&whole, 1));
}

void write_file_atomically(const std::filesystem::path& path,
                           std::span<const std::string_view> pieces) {
  AtomicFileWriter file(path);
  for (std::string_view p : pieces) file.write(p);
  file.commit();
}

AtomicFileWriter::AtomicFileWriter(std::filesystem::path path)
    : path_(std::move(path)), temporary_(path_.string() + ".tmp") {
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + temporary_.string());
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFileWriter::write(std::string_view bytes) {
  out_.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out_) throw std::runtime_error("error while writing " + temporary_.string());
}

void AtomicFileWriter::commit() {
  out_.flush();
  out_.close();
  if (!out_) throw std::runtime_error("error while writing " + temporary_.string());
  std::filesystem::rename(temporary_, path_);
  committed_ = true;
}

}  // namespace wheelsoil
