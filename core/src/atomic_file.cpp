#include "bouncekit/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <system_error>

#include "bouncekit/error.hpp"

namespace bouncekit {
namespace fs = std::filesystem;

namespace {
fs::path temp_name_for(const fs::path& target) {
  // pid + counter: unique across threads and concurrent processes.
  static std::atomic<unsigned> counter{0};
  // Built by appending: GCC 12 gives a false -Wrestrict on "." + std::string (GCC PR 105329).
  std::string name(".");
  name.append(target.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  name.append(".").append(std::to_string(counter++));
  return target.parent_path() / name;
}
}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)), temp_(temp_name_for(target_)) {
  if (target_.has_parent_path() && !target_.parent_path().empty()) ensure_directory(target_.parent_path());
  out_.open(temp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw IoError("cannot create output file '" + target_.string() + "' (temporary '" + temp_.string() + "')");
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) throw IoError("write failed for output file '" + target_.string() + "'");
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw IoError("cannot rename '" + temp_.string() + "' to '" + target_.string() + "': " + ec.message());
  committed_ = true;
}

void write_file_atomic(const fs::path& target, std::string_view content) {
  AtomicFile f(target);
  f.stream() << content;
  f.commit();
}

void ensure_directory(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw IoError("cannot create output directory '" + dir.string() + "'" + (ec ? ": " + ec.message() : ""));
}

}  // namespace bouncekit
