#pragma once
// EXT_meshopt_compression (and its later name KHR_meshopt_compression): buffer views whose bytes
// are meshoptimizer's vertex or index codec, decoded by meshoptimizer's own decoders (Debian's
// libmeshoptimizer, which reject malformed data without reading or writing out of bounds) and
// un-filtered (octahedral normals, quaternions, exponential floats). Used by gltf_loader.cpp.
#include "scene/work_budget.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace tinygltf {
class Model;
}

namespace motorka::scenefile {

// The fallback buffers (the extension's `fallback: true`, often without a uri) replaced in the
// file's JSON by a 4-byte stand-in, which tinygltf would otherwise refuse to load: nothing reads
// them once the compressed views are decoded. True if any was.
bool stubMeshoptFallbacks(nlohmann::json& gltf);

// Each compressed buffer view decoded into a buffer of its own (count x byteStride bytes) and
// pointed at it. Throws GltfError (one line, naming `name` and the view) for a bad one.
void decodeMeshoptViews(tinygltf::Model& model, const std::string& name, WorkMeter* meter = nullptr);

}  // namespace motorka::scenefile
