#include "render/shadow_plan.hpp"

#include "scene/shadow_views.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace motorka::render {

ShadowPlan planShadows(const Scene& scene, const std::vector<Light>& lights, size_t maxViews) {
  ShadowPlan plan;
  for (const Light& light : lights) {
    glm::uvec4 info(0);
    if (light.shadow == ShadowTechnique::Map) {
      plan.shadowLightMask |= 1u << plan.perLight.size();
      if (!light.hasCone()) plan.cubeLightMask |= 1u << plan.perLight.size();
      std::vector<glm::dmat4> views = shadowViews(light);
      // Row 0 of P * V has length 1 / tan(half fov).
      for (const glm::dmat4& m : views) plan.tanHalf.push_back(1.0 / glm::length(glm::dvec3(m[0][0], m[1][0], m[2][0])));
      info = glm::uvec4(uint32_t(plan.views.size()), uint32_t(views.size()), light.hasCone() ? 1u : 0u, 0u);
      plan.views.insert(plan.views.end(), views.begin(), views.end());
    } else if (light.shadow == ShadowTechnique::Planar) {
      if (plan.planar) throw std::invalid_argument("only one light can cast planar shadows");
      plan.planar = planarShadowMatrix(scene.shadowPlane, light.position);
    }
    plan.perLight.push_back(info);
  }
  if (plan.views.size() > maxViews) {
    throw std::invalid_argument("too many shadow views (" + std::to_string(plan.views.size()) + ", at most " +
                                std::to_string(maxViews) + ": a point light takes 6, a cone light 1)");
  }
  return plan;
}

void encloseCasters(ShadowPlan& plan, const std::vector<Light>& lights, const std::vector<glm::dvec3>& casterCorners) {
  ShadowPlan out;
  out.planar = plan.planar;
  out.shadowLightMask = plan.shadowLightMask;
  for (size_t i = 0; i < plan.perLight.size(); ++i) {
    glm::uvec4 info = plan.perLight[i];
    const uint32_t first = info.x, count = info.y;
    std::optional<EnclosingView> one;
    if ((plan.cubeLightMask >> i) & 1u) {
      one = enclosingView(glm::dvec3(lights[i].position) / double(lights[i].position.w), casterCorners);
    }
    info.x = uint32_t(out.views.size());
    if (one) {
      info.y = 1;
      out.views.push_back(one->viewProj);
      out.tanHalf.push_back(one->tanHalf);
    } else {
      out.cubeLightMask |= plan.cubeLightMask & (1u << i);
      for (uint32_t v = first; v < first + count; ++v) {
        out.views.push_back(plan.views[v]);
        out.tanHalf.push_back(plan.tanHalf[v]);
      }
    }
    out.perLight.push_back(info);
  }
  plan = std::move(out);
}

std::vector<uint32_t> shaderLightOrder(const ShadowPlan& plan) {
  std::vector<uint32_t> order(plan.perLight.size());
  for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
  auto rank = [&](uint32_t i) { return plan.perLight[i].y == 6 ? 0 : plan.perLight[i].y > 0 ? 1 : 2; };
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return rank(a) < rank(b); });
  return order;
}

ShadowPlan reorder(const ShadowPlan& plan, const std::vector<uint32_t>& order) {
  ShadowPlan out;
  out.planar = plan.planar;
  for (uint32_t k = 0; k < order.size(); ++k) {
    glm::uvec4 info = plan.perLight[order[k]];
    const uint32_t first = info.x;
    info.x = uint32_t(out.views.size());
    for (uint32_t v = first; v < first + info.y; ++v) {
      out.views.push_back(plan.views[v]);
      out.tanHalf.push_back(plan.tanHalf[v]);
    }
    if (info.y > 0) out.shadowLightMask |= 1u << k;
    if (info.y == 6) out.cubeLightMask |= 1u << k;
    out.perLight.push_back(info);
  }
  return out;
}

uint32_t reorderMask(uint32_t mask, const std::vector<uint32_t>& order) {
  uint32_t out = 0;
  for (uint32_t k = 0; k < order.size(); ++k) out |= ((mask >> order[k]) & 1u) << k;
  return out;
}

std::optional<ShadowReceiver> shadowReceiver(const glm::dmat4& model, const glm::dmat4& cameraClip, const Box& bounds) {
  if (outsideView(cameraClip, bounds)) return std::nullopt;
  return ShadowReceiver{model, cameraClip, bounds, viewVolume(cameraClip)};
}

ShadowCoverage shadowCoverage(const glm::dmat4& view, const NdcRect& casters, const std::vector<ShadowReceiver>& receivers) {
  ShadowCoverage coverage;
  for (const ShadowReceiver& r : receivers) {
    const glm::dmat4 lightClip = view * r.model;
    std::vector<glm::dvec4> planes = r.planes;
    for (const glm::dvec4& p : viewVolume(lightClip)) planes.push_back(p);
    for (const glm::dvec4& p : rectPlanes(lightClip, casters)) planes.push_back(p);
    const std::vector<glm::dvec3> both = clipBox(r.bounds, planes);
    if (both.empty()) continue;
    coverage.inView.add(footprint(lightClip, both));
    coverage.onScreen.add(footprint(r.cameraClip, both));
  }
  return coverage;
}

ShadowCrop cropShadowView(const ShadowCoverage& coverage, double pixelsPerNdcArea, const ShadowResolutionRule& rule) {
  const NdcRect square = squareAround(coverage.inView, 0.03);
  ShadowCrop crop;
  crop.half = (square.x1 - square.x0) / 2;
  crop.cropFromView = cropTo(square);
  crop.rect = glm::vec4(float((square.x0 + square.x1) / 2), float((square.y0 + square.y1) / 2), float(crop.half), 0.0f);
  crop.size = shadowViewSize(coverage.onScreen.area() * pixelsPerNdcArea, coverage.inView.area() / square.area(), rule);
  return crop;
}

}  // namespace motorka::render
