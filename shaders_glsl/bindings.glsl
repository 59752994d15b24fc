// Descriptor bindings, push constants and specialization constants shared by every stage.
#include "interface.h"

layout(std140, set = 0, binding = MOTORKA_BINDING_FRAME) uniform Frame {
  FrameData frame;
};

layout(std430, set = 0, binding = MOTORKA_BINDING_OBJECTS) readonly buffer Objects {
  ObjectData objects[];
};

layout(std430, set = 0, binding = MOTORKA_BINDING_COUNTERS) buffer Counters {
  uint fragments;
} counters;

layout(set = MOTORKA_SET_SHADOW_MAPS, binding = 0) uniform sampler2DArrayShadow shadowMaps;

layout(set = MOTORKA_SET_TEXTURE, binding = 0) uniform sampler2D diffuseTexture;

layout(push_constant) uniform Push {
  uint objectIndex;
  uint view;  // 0: the camera; k > 0: shadow view k - 1
} push;

layout(constant_id = MOTORKA_SPEC_SHADING) const int kShading = MOTORKA_SHADING_PHONG;
layout(constant_id = MOTORKA_SPEC_TEXTURED) const bool kTextured = false;
layout(constant_id = MOTORKA_SPEC_PASS) const int kPass = MOTORKA_PASS_COLOR;
layout(constant_id = MOTORKA_SPEC_COUNT) const bool kCountFragments = false;
