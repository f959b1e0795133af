#include "reference/core/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <unistd.h>

#include "reference/core/input_error.hpp"

namespace gsm {

namespace {
std::string reason() { return std::strerror(errno); }
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  // "x": never reuse (and so never clobber) a file that happens to carry the partial name.
  const std::string base = path_ + ".gsm-partial-" + std::to_string(::getpid());
  for (int attempt = 0; attempt < 100 && !file_; ++attempt) {
    partial_ = attempt == 0 ? base : base + "-" + std::to_string(attempt);
    file_ = std::fopen(partial_.c_str(), "wbx");
    if (!file_ && errno != EEXIST) break;
  }
  if (!file_) throw IoError(path_ + ": cannot write (" + reason() + ")");
}

AtomicFile::~AtomicFile() {
  if (!file_) return;
  std::fclose(file_);
  std::remove(partial_.c_str());
}

void AtomicFile::commit() {
  std::FILE* f = file_;
  file_ = nullptr;
  const bool written = std::ferror(f) == 0;
  const int saved = errno;  // the failed write's reason, which a successful fclose may overwrite
  if (std::fclose(f) != 0 || !written) {
    if (!written) errno = saved;
    const std::string why = reason();
    std::remove(partial_.c_str());
    throw IoError(path_ + ": cannot write (" + why + ")");
  }
  if (std::rename(partial_.c_str(), path_.c_str()) != 0) {
    const std::string why = reason();
    std::remove(partial_.c_str());
    throw IoError(path_ + ": cannot write (" + why + ")");
  }
}

void write_file_atomically(const std::string& path, std::string_view text) {
  AtomicFile out(path);
  if (!text.empty()) std::fwrite(text.data(), 1, text.size(), out.file());
  out.commit();
}

}  // namespace gsm
