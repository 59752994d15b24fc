// The words a scene file uses for the engine's enumerations.
#include "scene_file/scene_description.hpp"

namespace motorka::scenefile {

const char* surfaceName(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::Sphere: return "sphere";
    case SurfaceKind::Plane: return "plane";
    case SurfaceKind::Disc: return "disc";
    case SurfaceKind::Cylinder: return "cylinder";
    case SurfaceKind::ClosedCylinder: return "closedCylinder";
    case SurfaceKind::Paraboloid: return "paraboloid";
    case SurfaceKind::Torus: return "torus";
    case SurfaceKind::Flag: return "flag";
    case SurfaceKind::Mesh: return "mesh";
  }
  return "?";
}

const char* shadingName(ShadingMode mode) {
  switch (mode) {
    case ShadingMode::Gouraud: return "gouraud";
    case ShadingMode::Phong: return "phong";
    case ShadingMode::Npr: return "npr";
  }
  return "?";
}

const char* shadowName(ShadowTechnique technique) {
  switch (technique) {
    case ShadowTechnique::None: return "none";
    case ShadowTechnique::Map: return "map";
    case ShadowTechnique::Planar: return "planar";
  }
  return "?";
}

const char* filterName(FilterKind filter) {
  switch (filter) {
    case FilterKind::Nearest: return "nearest";
    case FilterKind::Linear: return "linear";
    case FilterKind::Trilinear: return "trilinear";
  }
  return "?";
}

}  // namespace motorka::scenefile
