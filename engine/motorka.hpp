#pragma once
// The engine's public face, for programs of their own (find_package(motorka) or pkg-config motorka):
// geometry and scenes in plain C++ and GLM, scene files, images, the ray-cast reference and a
// headless renderer, the error budget. No Vulkan types appear in any of these headers.
#include "budget/budget_renderer.hpp"
#include "geometry/geometry.hpp"
#include "geometry/polygon_mesh.hpp"
#include "geometry/surfaces.hpp"
#include "image/flip.hpp"
#include "image/flip_stats.hpp"
#include "image/image.hpp"
#include "reference/ray_caster.hpp"
#include "render/offscreen_renderer.hpp"
#include "scene/animated_object.hpp"
#include "scene/scene.hpp"
#include "scene_file/scene_builder.hpp"
#include "scene_file/scene_reader.hpp"
