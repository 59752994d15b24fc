#pragma once
// What loading a scene may make: triangles drawn per frame and host memory for meshes, textures
// and buffers. Each figure is estimated before the thing is made (a surface's vertices from its
// n and m, a texture's pixels from its header, a glTF accessor's elements from its count), so a
// small file that claims a huge mesh or picture is refused before anything is allocated.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace motorka {

// Every bundled scene, example and benchmark point draws far fewer (the largest, the scaling
// benchmark's 100,000 spheres, 12.8 million; LuxoGrandpa at the sweep's N = 512, 8 million).
inline constexpr uint64_t kDefaultMaxTriangles = 64'000'000;

struct WorkBudget {
  uint64_t maxTriangles = kDefaultMaxTriangles;  // 0: no bound
  uint64_t maxBytes = 0;                         // 0: defaultMaxMemory()
};

// Half the machine's physical memory: a file cannot make motorka take the machine.
uint64_t defaultMaxMemory();

// The budget every scene is loaded under unless its loader is given another: the command line's
// --max-triangles and --max-memory (process-wide, set before loading).
WorkBudget processWorkBudget();
void setProcessWorkBudget(const WorkBudget& budget);

// "64M", "512MiB", "2G", "1.5 GB", "123456" (bytes): binary units. Throws std::invalid_argument.
uint64_t parseMemorySize(const std::string& text);
// "1.4 GiB", "512 MiB", "900 KiB".
std::string formatBytes(uint64_t bytes);

class BudgetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Keeps the running totals of one scene's loading against its budget.
class WorkMeter {
 public:
  explicit WorkMeter(WorkBudget budget = {});
  // Throws BudgetError naming `what` and the figures when the total would pass the bound.
  void claimBytes(uint64_t bytes, const std::string& what);
  void claimTriangles(uint64_t triangles, const std::string& what);
  uint64_t bytes() const { return bytes_; }
  uint64_t triangles() const { return triangles_; }
  const WorkBudget& budget() const { return budget_; }

 private:
  WorkBudget budget_;
  uint64_t bytes_ = 0, triangles_ = 0;
};

}  // namespace motorka
