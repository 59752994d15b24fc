#pragma once
// `motorka bench --shard K/N` runs every N-th configuration of the sweep from the K-th and says so
// in shard.json beside its results; `motorka bench --merge DIR...` checks that the folders are the
// N shards of one plan, each once, and writes the whole report from them: results in the plan's
// order, plots drawn anew, shard 1's engine costs, every shard's reference images.
#include "bench_sweep.hpp"
#include "options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace motorka::app {

// shard.json: which part of which plan a folder holds (every bench run writes it; unsharded is 1/1).
void writeShardFile(const std::filesystem::path& dir, Shard shard, const std::vector<Config>& plan,
                    const std::vector<size_t>& indices);

// Throws std::runtime_error with one line when the folders are not one plan's shards, each once.
// Returns the number of configurations written.
size_t mergeShards(const std::vector<std::string>& dirs, const std::filesystem::path& out, const std::string& command);

}  // namespace motorka::app
