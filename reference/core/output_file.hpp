#pragma once
// Every file gsm writes goes through here: it is written beside its target under a fresh name and renamed into
// place only when complete, so a failed or interrupted run never leaves a half-written file where the user's old
// one was. Failures are IoError naming the path and the system's reason.
#include <cstdio>
#include <string>
#include <string_view>

namespace gsm {

void write_file_atomically(const std::string& path, std::string_view text);

// For writers that stream (fprintf): write to file(), then commit(); destroyed uncommitted, the partial file is
// removed and the target left untouched.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();
  std::FILE* file() const { return file_; }
  void commit();

 private:
  std::string path_, partial_;
  std::FILE* file_ = nullptr;
};

}  // namespace gsm
