#include "gpu/embedded_shaders.hpp"

#include <stdexcept>
#include <string>

namespace motorka::shaders {

const Module& find(std::string_view name) {
  for (const Module* m : all()) {
    if (name == m->name) return *m;
  }
  throw std::runtime_error("no embedded shader named '" + std::string(name) + "'");
}

}  // namespace motorka::shaders
