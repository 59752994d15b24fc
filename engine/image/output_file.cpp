#include "image/output_file.hpp"

#include <array>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace motorka {
namespace {

// Temporary files being written, for the signal handler: fixed slots it can read without locks.
constexpr size_t kSlots = 64, kPathMax = 4096;
std::array<std::array<char, kPathMax>, kSlots> gTemp;
std::array<std::atomic<bool>, kSlots> gInUse;
// A signal's handler runs on any thread while others go on: it must not unlink the slots while a
// file is being made in one (the file would appear after it looked) nor let a new one be made
// before the process ends. The creating thread blocks the signals while it makes the file.
std::atomic<int> gCreating{0};
std::atomic<bool> gExiting{false};

// Creates the temporary file from `pattern` (mkstemps' XXXXXX) in a slot the signal handler sees
// before the file exists, so that no moment has a file on disk that the handler does not know.
// Returns the open descriptor (or -1 with errno) and sets `path` and `slot`.
int createTemp(const std::string& pattern, std::string& path, int& slot) {
  slot = -1;
  for (size_t i = 0; i < kSlots && pattern.size() < kPathMax; ++i) {
    bool expected = false;
    if (gInUse[i].compare_exchange_strong(expected, true)) {
      slot = int(i);
      break;
    }
  }
  char* name = nullptr;
  std::string local = pattern;
  if (slot >= 0) {
    // The handler may read the name while mkostemps fills it in: unlinking the half-made name
    // fails harmlessly.
    std::memcpy(gTemp[size_t(slot)].data(), pattern.c_str(), pattern.size() + 1);
    name = gTemp[size_t(slot)].data();
  } else {
    name = local.data();  // more than 64 at once: still written, only not cleaned up by a signal
  }
  sigset_t stop, previous;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, &previous);
  gCreating.fetch_add(1);
  int fd = -1, error = EINTR;
  if (!gExiting.load()) {  // else a handler is removing the files: the process is ending
    fd = ::mkostemps(name, 4, O_CLOEXEC);
    error = errno;
  }
  gCreating.fetch_sub(1);
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  path = name;
  if (fd < 0 && slot >= 0) gInUse[size_t(slot)].store(false);
  errno = error;
  return fd;
}

void releaseTemp(int slot) {
  if (slot >= 0) gInUse[size_t(slot)].store(false);
}

extern "C" void removeTempsAndExit(int signal) {
  gExiting.store(true);
  while (gCreating.load() > 0) {
  }  // another thread is making a file (this one cannot be: it blocks the signals meanwhile)
  for (size_t i = 0; i < kSlots; ++i) {
    if (gInUse[i].load()) ::unlink(gTemp[i].data());  // async-signal-safe
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

std::string errnoText(int error) { return std::strerror(error ? error : EIO); }

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot write " + path + ": " + why);
}

std::string folderOf(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// The path a write lands on: symbolic links followed to what they name (which need not exist).
std::string resolveLinks(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    std::string target(size_t(st.st_size > 0 ? st.st_size : 4096) + 1, '\0');
    ssize_t n = ::readlink(p.c_str(), target.data(), target.size());
    if (n < 0) fail(path, errnoText(errno));
    target.resize(size_t(n));
    p = target.starts_with('/') ? target : folderOf(p) + "/" + target;
  }
  fail(path, "too many levels of symbolic links");
}

mode_t processUmask() {
  static const mode_t mask = [] {
    mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
}

// Writes through `fd` (which the FILE* takes over); returns an error text.
std::string writeThrough(int fd, const OutputWriter& write) {
  std::FILE* file = ::fdopen(fd, "wb");
  if (!file) {
    int error = errno;
    ::close(fd);
    return errnoText(error);
  }
  errno = 0;
  std::string error = write(file);
  if (error.empty() && std::fflush(file) != 0) error = errnoText(errno);
  if (error.empty() && std::ferror(file)) error = errnoText(errno);
  if (std::fclose(file) != 0 && error.empty()) error = errnoText(errno);
  return error;
}

std::string explain(const std::string& error) {
  if (error == std::strerror(EPIPE)) return error + " (the reader closed the pipe)";
  return error;
}

}  // namespace

bool isStandardOutput(const std::string& path) { return path == "-"; }

void installOutputCleanup() {
  static const bool installed = [] {
    std::signal(SIGPIPE, SIG_IGN);
    for (int s : {SIGINT, SIGTERM}) {
      struct sigaction action {};
      action.sa_handler = removeTempsAndExit;
      sigemptyset(&action.sa_mask);
      ::sigaction(s, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

void writeOutput(const std::string& path, const OutputWriter& write) {
  if (path.empty()) fail("''", "an empty path");
  if (isStandardOutput(path)) {
    std::fflush(stdout);
    int fd = ::dup(STDOUT_FILENO);
    if (fd < 0) fail("standard output", errnoText(errno));
    std::string error = writeThrough(fd, write);
    if (!error.empty()) fail("standard output", explain(error));
    return;
  }
  const std::string target = resolveLinks(path);
  struct stat st {};
  const bool exists = ::stat(target.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) fail(path, "it is a folder");
  if (exists && !S_ISREG(st.st_mode)) {
    // A FIFO, a device or a socket: written straight through, never replaced.
    int fd = ::open(target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) fail(path, errnoText(errno));
    std::string error = writeThrough(fd, write);
    if (!error.empty()) fail(path, explain(error));
    return;
  }
  // A regular file, or none yet: a unique temporary file beside it, renamed over it.
  std::string name = target.substr(target.rfind('/') == std::string::npos ? 0 : target.rfind('/') + 1);
  std::string pattern;
  int slot = -1;
  int fd = createTemp(folderOf(target) + "/." + name + ".XXXXXX.tmp", pattern, slot);
  if (fd < 0) fail(path, errnoText(errno));
  // mkstemp makes the file 0600; give it what a new file (or the file it replaces) would have.
  ::fchmod(fd, exists ? (st.st_mode & 07777) : (0666 & ~processUmask()));
  std::string error = writeThrough(fd, write);
  if (error.empty() && ::rename(pattern.c_str(), target.c_str()) != 0) error = errnoText(errno);
  if (!error.empty()) ::unlink(pattern.c_str());
  releaseTemp(slot);
  if (!error.empty()) fail(path, explain(error));
}

void writeTextOutput(const std::string& path, const std::string& text) {
  writeOutput(path, [&text](std::FILE* file) -> std::string {
    if (!text.empty() && std::fwrite(text.data(), 1, text.size(), file) != text.size()) return errnoText(errno);
    return {};
  });
}

}  // namespace motorka
