#include "image/input_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>

namespace motorka {

std::string readInput(const std::string& path, size_t limit, const std::string& what) {
  auto fail = [&](const std::string& why) { return std::runtime_error("cannot read " + what + " " + path + ": " + why); };
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw fail("it is a folder");
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw fail(std::strerror(errno));
  std::string bytes;
  char chunk[1 << 16];
  size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, file)) > 0) {
    if (bytes.size() + n > limit) {
      std::fclose(file);
      throw fail("larger than " + std::to_string(limit >> 20) + " MiB");
    }
    bytes.append(chunk, n);
  }
  const bool bad = std::ferror(file) != 0;
  const int error = errno;
  std::fclose(file);
  if (bad) throw fail(std::strerror(error ? error : EIO));
  return bytes;
}

}  // namespace motorka
