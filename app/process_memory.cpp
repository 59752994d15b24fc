#include "process_memory.hpp"

#include <fstream>
#include <malloc.h>
#include <unistd.h>

namespace motorka::app {

long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

void keepFramesInHeap() { mallopt(M_MMAP_THRESHOLD, 32 << 20); }

long trimmedResidentKiB() {
  malloc_trim(0);
  return residentKiB();
}

}  // namespace motorka::app
