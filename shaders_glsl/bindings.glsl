// Descriptor bindings and push constants shared by every motorka stage.
#include "interface.h"

layout(std140, set = 0, binding = MOTORKA_BINDING_FRAME) uniform Frame {
  FrameData frame;
};

layout(std430, set = 0, binding = MOTORKA_BINDING_OBJECTS) readonly buffer Objects {
  ObjectData objects[];
};

layout(push_constant) uniform Push {
  uint objectIndex;
} push;
