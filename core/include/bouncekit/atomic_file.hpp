#pragma once
// Outputs are written to a temporary file beside the target and renamed into
// place on commit(), so a crash or an error never leaves a half-written file.
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace bouncekit {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, close, rename; throws IoError naming the file
  const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Convenience: the whole content at once.
void write_file_atomic(const std::filesystem::path& target, std::string_view content);

// Creates the directory (and parents), or throws IoError naming it.
void ensure_directory(const std::filesystem::path& dir);

}  // namespace bouncekit
