// Descriptor bindings, push constants and specialization constants shared by every stage.
#include "interface.h"

layout(std140, set = 0, binding = MOTORKA_BINDING_FRAME) uniform Frame {
  FrameData frame;
};

layout(std430, set = 0, binding = MOTORKA_BINDING_OBJECTS) readonly buffer Objects {
  ObjectData objects[];
};

#if defined(MOTORKA_SKINNED)
layout(std430, set = 0, binding = MOTORKA_BINDING_JOINTS) readonly buffer Joints {
  mat4 joints[];
};
#endif

#if defined(MOTORKA_MORPHED)
layout(std430, set = 0, binding = MOTORKA_BINDING_MORPHS) readonly buffer Morphs {
  vec4 morphs[];
};
#endif

#if defined(MOTORKA_COUNT_FRAGMENTS)
layout(std430, set = 0, binding = MOTORKA_BINDING_COUNTERS) buffer Counters {
  uint fragments;
} counters;
#endif

layout(set = MOTORKA_SET_SHADOW_MAPS, binding = 0) uniform sampler2DArrayShadow shadowMaps;

layout(set = MOTORKA_SET_TEXTURE, binding = 0) uniform sampler2D diffuseTexture;
layout(set = MOTORKA_SET_TEXTURE, binding = 1) uniform sampler2D emissionTexture;
layout(set = MOTORKA_SET_TEXTURE, binding = 2) uniform sampler2D metallicRoughnessTexture;
layout(set = MOTORKA_SET_TEXTURE, binding = 3) uniform sampler2D occlusionTexture;
layout(set = MOTORKA_SET_TEXTURE, binding = 4) uniform sampler2D normalTexture;

layout(push_constant) uniform Push {
  PushData draw;
} push;

// Shaders read single members of objects[push.draw.object.x], never a copy of the whole record:
// a copy is a load of every member for every vertex or pixel.
#define OBJECT objects[push.draw.object.x]

layout(constant_id = MOTORKA_SPEC_SHADING) const int kShading = MOTORKA_SHADING_PHONG;
layout(constant_id = MOTORKA_SPEC_DEFORM) const bool kDeform = false;
layout(constant_id = MOTORKA_SPEC_TWO_SIDED) const bool kTwoSided = false;
layout(constant_id = MOTORKA_SPEC_ALPHA) const int kAlphaMode = MOTORKA_ALPHA_OPAQUE;
layout(constant_id = MOTORKA_SPEC_EMISSION_MAP) const bool kEmissionMap = false;
layout(constant_id = MOTORKA_SPEC_PBR_MAPS) const uint kPbrMaps = 0u;
layout(constant_id = MOTORKA_SPEC_POINTS) const bool kPoints = false;
// lavapipe runs a branch's code under a mask even where no lane takes it: a frame without shadow
// maps paid for the 3x3 PCF of every light until the lookups were compiled out (Phong at 1280x720
// took 38 ms instead of 14). So how many lights look up maps (they come first, see
// MOTORKA_FOR_EACH_LIGHT), and which test a cone, are specialization constants.
layout(constant_id = MOTORKA_SPEC_SHADOW_LIGHTS) const uint kShadowLights = 0u;  // lights 0 .. n-1
layout(constant_id = MOTORKA_SPEC_CONE_LIGHTS) const uint kConeLights = 0u;
layout(constant_id = MOTORKA_SPEC_EXEMPT_LIGHTS) const uint kExemptLights = 0u;
layout(constant_id = MOTORKA_SPEC_DIRECTIONAL_LIGHTS) const uint kDirectionalLights = 0u;
layout(constant_id = MOTORKA_SPEC_CUBE_LIGHTS) const uint kCubeShadowLights = 0u;  // of those, 0 .. n-1
// The lighting loops run to a compile-time count. lavapipe (Mesa 22.3) recompiles a shader, on
// every bind, with the uniform values that steer its branches and loops inlined, for as long as
// that halves the shader; with the count and the lights' cone tests read from the frame's uniform
// buffer, it rebuilt the Gouraud vertex shader on every frame (65 ms a frame without Mesa's disk
// cache, 1-2 ms with it). So no branch or loop here depends on uniform values alone.
layout(constant_id = MOTORKA_SPEC_LIGHTS) const uint kLightCount = 1u;

// The material's emitted colour (PushData.object.yzw).
vec3 emission() { return uintBitsToFloat(push.draw.object.yzw); }

bool hasBit(uint mask, uint i) { return (mask & (1u << i)) != 0u; }
