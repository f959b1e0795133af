#pragma once
// Every file gsm writes goes through here: it is written beside its target under a fresh name and renamed into
// place only when complete, so a failed or interrupted run never leaves a half-written file where the user's old
// one was. Failures are IoError naming the path and the system's reason.
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

namespace gsm {

void write_file_atomically(const std::string& path, std::string_view text);

// Numbers in the files' text as printf's %.17g and %d write them (and an ostream at precision 17), by std::to_chars:
// specified to match, and several times faster (the slices' PLY files hold about half a million coordinates on
// rockerarm).
inline void append_number(std::string& out, double v) {
  char text[32];
  out.append(text, std::to_chars(text, text + sizeof text, v, std::chars_format::general, 17).ptr);
}
template <class Int, std::enable_if_t<std::is_integral_v<Int>, int> = 0>
void append_number(std::string& out, Int v) {
  char text[24];
  out.append(text, std::to_chars(text, text + sizeof text, v).ptr);
}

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
