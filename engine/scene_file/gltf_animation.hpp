#pragma once
// A glTF animation as the engine's tracks (scene/animated_object.hpp): each channel's sampler
// (LINEAR, STEP or CUBICSPLINE keys; rotations as quaternions, interpolated on the sphere) drives
// its node's translation, rotation or scale, and every track loops with the animation's length.
// Morph target weights are not animated (a warning says so). Used by gltf_loader.cpp.
#include "scene/animated_object.hpp"
#include "scene_file/gltf_accessors.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
}

namespace motorka::scenefile {

struct GltfAnimation {
  std::string name;  // the file's, or "animation K"
  double length = 0.0;  // seconds: the last key of any channel
  std::map<int, TransformTracks> nodes;  // by node index
  std::map<int, std::vector<Track<double>>> weights;  // by node index: a track per morph target
};

// The animation `which` names: empty for the first, a number for that index, else its name.
// None when the file has no animations (and `which` is empty). Throws GltfError naming the
// animations there are when `which` names none, and for a bad channel or sampler.
std::optional<GltfAnimation> readAnimation(const tinygltf::Model& model, const GltfAccessors& accessors, const std::string& which,
                                           std::vector<std::string>& warnings, const std::string& name);

}  // namespace motorka::scenefile
