#include "image/input_paths.hpp"

#include <algorithm>
#include <mutex>

namespace motorka {
namespace {

namespace fs = std::filesystem;

std::mutex allowedMutex;
std::vector<fs::path> allowed;  // canonical

// `inner` is `outer` or lies below it (both canonical: no '.', '..' or links left).
bool within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // the empty last element of a path ending in '/'
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}

fs::path canonicalFolder(const fs::path& folder) {
  std::error_code ec;
  fs::path c = fs::canonical(folder.empty() ? fs::path(".") : folder, ec);
  return ec ? fs::path() : c;
}

}  // namespace

void allowInputFolder(const fs::path& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputPathError("no such folder: " + folder.string());
  const fs::path c = canonicalFolder(folder);
  std::lock_guard lock(allowedMutex);
  if (std::find(allowed.begin(), allowed.end(), c) == allowed.end()) allowed.push_back(c);
}

void allowInputFolders(const std::string& list) {
  size_t start = 0;
  while (start <= list.size()) {
    const size_t end = std::min(list.find(':', start), list.size());
    if (end > start) allowInputFolder(list.substr(start, end - start));
    start = end + 1;
  }
}

void clearAllowedInputFolders() {
  std::lock_guard lock(allowedMutex);
  allowed.clear();
}

std::vector<fs::path> allowedInputFolders() {
  std::lock_guard lock(allowedMutex);
  return allowed;
}

std::string nonRegularKind(const fs::path& path) {
  std::error_code ec;
  switch (fs::status(path, ec).type()) {
    case fs::file_type::directory: return "a folder";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "";
  }
}

namespace {

// `real` (links followed) lies in the naming file's folder, the working directory or an allowed folder.
bool insideAllowedFolders(const fs::path& real, const fs::path& namingFolder) {
  std::error_code ec;
  std::vector<fs::path> roots = allowedInputFolders();
  roots.push_back(canonicalFolder(namingFolder));
  roots.push_back(canonicalFolder(fs::current_path(ec)));
  return std::any_of(roots.begin(), roots.end(), [&](const fs::path& r) { return !r.empty() && within(real, r); });
}

}  // namespace

fs::path resolveNamedInput(const std::string& name, const fs::path& namingFolder) {
  const fs::path folder = namingFolder.empty() ? fs::path(".") : namingFolder;
  const fs::path path = folder / name;  // an absolute name replaces the folder
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec) throw InputPathError("no such file: " + path.string());
  if (!insideAllowedFolders(real, folder)) {
    throw InputPathError("'" + name + "' is outside the folders motorka may read (" +
                         (real == fs::absolute(path, ec).lexically_normal() ? std::string() : "it leads to " + real.string() + "; ") +
                         "the folder of the file that names it, the working directory and --allow-path folders)");
  }
  if (const std::string kind = nonRegularKind(real); !kind.empty()) throw InputPathError("'" + name + "' is " + kind + ", not a file");
  return path;
}

fs::path resolveNamedOutput(const std::string& name, const fs::path& namingFolder) {
  const fs::path folder = namingFolder.empty() ? fs::path(".") : namingFolder;
  const fs::path path = folder / name;
  std::error_code ec;
  if (fs::exists(path, ec)) {
    resolveNamedInput(name, namingFolder);  // the same rule as for reading it, links followed
    return path;
  }
  // Not there yet: where it would be, its existing folders' links followed.
  const fs::path real = fs::weakly_canonical(path, ec);
  if (ec || !insideAllowedFolders(real, folder)) {
    throw InputPathError("'" + name + "' is outside the folders motorka may write in (the folder of the file that names it, "
                         "the working directory and --allow-path folders)");
  }
  return path;
}

}  // namespace motorka
