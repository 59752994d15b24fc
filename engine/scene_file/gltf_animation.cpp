#include "scene_file/gltf_animation.hpp"

#include "scene_file/gltf_loader.hpp"

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

namespace motorka::scenefile {
namespace {

int chooseAnimation(const tinygltf::Model& m, const std::string& which, const std::string& name) {
  if (which.empty()) return 0;
  for (size_t i = 0; i < m.animations.size(); ++i) {
    if (m.animations[i].name == which || std::to_string(i) == which) return int(i);
  }
  std::string there;
  for (size_t i = 0; i < m.animations.size(); ++i) {
    there += (i ? ", " : "") + std::to_string(i) + (m.animations[i].name.empty() ? "" : " '" + m.animations[i].name + "'");
  }
  throw GltfError(name + ": no animation '" + which + "' (" + (there.empty() ? "the file has none" : "the file has " + there) + ")");
}

Interpolation interpolationOf(const std::string& mode, const GltfAccessors& accessors, const std::string& what) {
  if (mode == "LINEAR" || mode.empty()) return Interpolation::Linear;
  if (mode == "STEP") return Interpolation::Step;
  if (mode == "CUBICSPLINE") return Interpolation::CubicSpline;
  accessors.fail(what + ": unknown interpolation '" + mode + "'");
}

// A sampler's keys: its input times (finite, increasing) and its output values, three per key
// (in-tangent, value, out-tangent) for CUBICSPLINE.
template <class T, int C>
Track<T> track(const tinygltf::AnimationSampler& s, const GltfAccessors& accessors, const std::string& what, T (*make)(const glm::vec<C, float>&)) {
  Track<T> out;
  out.interpolation = interpolationOf(s.interpolation, accessors, what);
  const std::vector<float> times = accessors.values(s.input, what + " input", 1);
  const std::vector<glm::vec<C, float>> values = accessors.vectors<C>(s.output, what + " output");
  const size_t per = out.interpolation == Interpolation::CubicSpline ? 3 : 1;
  if (values.size() != times.size() * per) {
    accessors.fail(what + ": " + std::to_string(values.size()) + " output values for " + std::to_string(times.size()) + " key times");
  }
  for (size_t k = 0; k < times.size(); ++k) {
    if (times[k] < 0.0f || (k > 0 && !(times[k] > times[k - 1]))) accessors.fail(what + ": key times must increase from 0 (key " + std::to_string(k) + ")");
    Keyframe<T> key;
    key.time = double(times[k]);
    if (per == 3) {
      key.inTangent = make(values[3 * k]);
      key.value = make(values[3 * k + 1]);
      key.outTangent = make(values[3 * k + 2]);
    } else {
      key.value = make(values[k]);
    }
    out.keys.push_back(key);
  }
  out.loop = true;
  return out;
}

glm::dvec3 vector3(const glm::vec3& v) { return glm::dvec3(v); }

// A weights channel: K weights a key (K the node's mesh's targets), in-tangents, values and
// out-tangents K each for CUBICSPLINE; one scalar track per target.
std::vector<Track<double>> weightTracks(const tinygltf::Model& m, int node, const tinygltf::AnimationSampler& s, const GltfAccessors& accessors,
                                        const std::string& what) {
  const tinygltf::Node& n = m.nodes[size_t(node)];
  size_t targets = 0;
  if (n.mesh >= 0 && size_t(n.mesh) < m.meshes.size()) {
    for (const auto& p : m.meshes[size_t(n.mesh)].primitives) targets = std::max(targets, p.targets.size());
  }
  if (targets == 0) accessors.fail(what + ": animates the weights of a node whose mesh has no morph targets");
  Track<double> shape;
  shape.interpolation = interpolationOf(s.interpolation, accessors, what);
  shape.loop = true;
  const std::vector<float> times = accessors.values(s.input, what + " input", 1);
  const std::vector<float> values = accessors.values(s.output, what + " output", 1);
  const size_t per = shape.interpolation == Interpolation::CubicSpline ? 3 : 1;
  if (values.size() != times.size() * per * targets) {
    accessors.fail(what + ": " + std::to_string(values.size()) + " weights for " + std::to_string(times.size()) + " key times and " +
                   std::to_string(targets) + " targets");
  }
  std::vector<Track<double>> out(targets, shape);
  for (size_t k = 0; k < times.size(); ++k) {
    if (times[k] < 0.0f || (k > 0 && !(times[k] > times[k - 1]))) accessors.fail(what + ": key times must increase from 0 (key " + std::to_string(k) + ")");
    for (size_t t = 0; t < targets; ++t) {
      Keyframe<double> key;
      key.time = double(times[k]);
      const size_t at = k * per * targets + t;
      if (per == 3) {
        key.inTangent = values[at];
        key.value = values[at + targets];
        key.outTangent = values[at + 2 * targets];
      } else {
        key.value = values[at];
      }
      out[t].keys.push_back(key);
    }
  }
  return out;
}
glm::dquat quaternion(const glm::vec4& v) { return glm::dquat(double(v.w), double(v.x), double(v.y), double(v.z)); }

}  // namespace

std::optional<GltfAnimation> readAnimation(const tinygltf::Model& m, const GltfAccessors& accessors, const std::string& which,
                                           std::vector<std::string>& warnings, const std::string& name) {
  if (m.animations.empty() && which.empty()) return std::nullopt;
  const int index = chooseAnimation(m, which, name);
  const tinygltf::Animation& a = m.animations[size_t(index)];
  GltfAnimation out;
  out.name = a.name.empty() ? "animation " + std::to_string(index) : a.name;
  for (size_t c = 0; c < a.channels.size(); ++c) {
    const tinygltf::AnimationChannel& ch = a.channels[c];
    const std::string what = "animation " + std::to_string(index) + " channel " + std::to_string(c);
    if (ch.sampler < 0 || size_t(ch.sampler) >= a.samplers.size()) accessors.fail(what + ": sampler " + std::to_string(ch.sampler) + " does not exist");
    if (ch.target_node < 0 || size_t(ch.target_node) >= m.nodes.size()) continue;  // no node: the channel is ignored, as the specification allows
    const tinygltf::AnimationSampler& s = a.samplers[size_t(ch.sampler)];
    if (ch.target_path == "translation") {
      out.nodes[ch.target_node].translation = track<glm::dvec3, 3>(s, accessors, what, vector3);
    } else if (ch.target_path == "scale") {
      out.nodes[ch.target_node].scale = track<glm::dvec3, 3>(s, accessors, what, vector3);
    } else if (ch.target_path == "rotation") {
      out.nodes[ch.target_node].rotation = track<glm::dquat, 4>(s, accessors, what, quaternion);
    } else if (ch.target_path == "weights") {
      out.weights[ch.target_node] = weightTracks(m, ch.target_node, s, accessors, what);
    } else {
      continue;
    }
    const double last = double(accessors.values(s.input, what + " input", 1).back());
    out.length = std::max(out.length, last);
  }
  // Every track repeats with the animation's length, from t = 0.
  for (auto& [node, tracks] : out.nodes) {
    if (tracks.translation) tracks.translation->loopSpan = out.length;
    if (tracks.scale) tracks.scale->loopSpan = out.length;
    if (tracks.rotation) tracks.rotation->loopSpan = out.length;
  }
  for (auto& [node, tracks] : out.weights)
    for (Track<double>& t : tracks) t.loopSpan = out.length;
  return out;
}

}  // namespace motorka::scenefile
