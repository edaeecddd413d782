#pragma once
// A text output file written through stdio, for the specimen's exports (a million lines with
// %.17g: a stream's formatting costs several times more); every failure names the file.
#include <cerrno>
#include <cstdio>
#include <memory>
#include <string>

#include "output_error.hpp"

namespace kolsky {

class TextFile {
 public:
  explicit TextFile(std::string path) : path_(std::move(path)), f_(std::fopen(path_.c_str(), "w"), &std::fclose) {
    if (!f_) throw OutputError(output_failure(path_, "creating the file", errno));
  }
  template <class... A>
  void line(const char* format, A... a) {
    if (std::fprintf(f_.get(), format, a...) < 0) throw OutputError(output_failure(path_, "writing", errno));
  }
  void close() {
    std::FILE* f = f_.release();
    if (std::fflush(f) != 0 || std::ferror(f)) {
      const int e = errno;
      std::fclose(f);
      throw OutputError(output_failure(path_, "writing", e));
    }
    if (std::fclose(f) != 0) throw OutputError(output_failure(path_, "closing", errno));
  }

 private:
  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f_;
};

}  // namespace kolsky
