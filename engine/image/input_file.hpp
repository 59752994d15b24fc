#pragma once
// Reading an input file whole, with a bound: a path may name a pipe or a device (/dev/zero) as
// well as a file, and no input motorka reads is larger than `limit` bytes.
#include <cstddef>
#include <string>

namespace motorka {

// Throws std::runtime_error("cannot read WHAT PATH: why") when it cannot be opened or read, is a
// folder, or holds more than `limit` bytes.
std::string readInput(const std::string& path, size_t limit, const std::string& what);

}  // namespace motorka
