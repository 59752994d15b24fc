#include "reference/traced_scene.hpp"

#include "reference/surface_shading.hpp"
#include "scene/morph.hpp"
#include "scene/skin.hpp"

#include "reference/surface_refinement.hpp"
#include "scene/transform.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <limits>
#include <stdexcept>
#include <string>

namespace motorka::reference {
namespace {

glm::dvec3 surfaceAt(const ParamSurface& s, const glm::dmat4& P, double u, double v) {
  ParamSurface::Xyz r = s.eval(Dnum2(u), Dnum2(v));
  return glm::dvec3(P * glm::dvec4(r.x.f, r.y.f, r.z.f, 1.0));
}

// One device for the process: creating one starts Embree's worker threads.
RTCDevice device() {
  static RTCDevice shared = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("Embree could not create a device (error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    return d;
  }();
  return shared;
}

}  // namespace

CellCount cellsFor(const ParamSurface& surface, const glm::dmat4& P, double pixelsPerUnit, double pixels) {
  constexpr int kSamples = 32;
  double worstU = 0, worstV = 0;
  bool seen = false;
  for (int a = 0; a < kSamples; ++a) {
    for (int b = 0; b < kSamples; ++b) {
      const double u0 = double(a) / kSamples, u1 = double(a + 1) / kSamples, um = (a + 0.5) / kSamples;
      const double v0 = double(b) / kSamples, v1 = double(b + 1) / kSamples, vm = (b + 0.5) / kSamples;
      const glm::dvec3 mid = surfaceAt(surface, P, um, vm);
      const double distance = glm::length(mid);  // the eye is at the origin of P's space
      if (!(distance > 0)) continue;
      seen = true;
      const double alongU = glm::length(mid - 0.5 * (surfaceAt(surface, P, u0, vm) + surfaceAt(surface, P, u1, vm)));
      const double alongV = glm::length(mid - 0.5 * (surfaceAt(surface, P, um, v0) + surfaceAt(surface, P, um, v1)));
      worstU = std::max(worstU, alongU * pixelsPerUnit / distance);
      worstV = std::max(worstV, alongV * pixelsPerUnit / distance);
    }
  }
  if (!seen) return {kSamples, kSamples};
  auto cells = [&](double worst) {
    const double n = std::ceil(kSamples * std::sqrt(worst / pixels));
    return int(std::clamp(std::isfinite(n) ? n : 1024.0, 1.0, 1024.0));
  };
  return {cells(worstU), cells(worstV)};
}

struct TracedScene::Impl {
  struct Part {
    int item = 0;
    bool transparent = false, caster = false;
    bool closed = false;  // a closed solid: only its faces toward the eye are seen, toward a light block
    double size = 1;  // the largest column of its placement: the scale of "close to the origin"
    glm::dmat4 P{1.0};  // the part's own frame to eye-relative world space
    glm::dmat3 normals{1.0};
    // A parametric surface, tessellated into cells.u x cells.v cells of two triangles each.
    std::shared_ptr<const ParamSurface> surface;
    SurfaceDomain domain;
    CellCount cells;
    // A triangle mesh: its vertices (the part's frame) and triangles (three indices each).
    MeshData mesh;
    std::vector<uint32_t> triangles;
    // Embree's copies (owned by the geometry, alive with the scene).
    const float* vertices = nullptr;
    const uint32_t* indices = nullptr;
  };

  struct Query {
    RTCIntersectContext context;  // first: Embree hands the filter this address
    const Impl* scene;
    Filter filter;
    const std::vector<uint64_t>* excluded;
  };

  glm::dvec3 eye;
  std::vector<DrawItem> draws;
  std::vector<Part> parts;
  RTCScene rtc = nullptr;
  size_t triangleCount = 0;

  static uint64_t key(unsigned geom, unsigned prim) { return (uint64_t(geom) << 32) | prim; }

  static void admit(const RTCFilterFunctionNArguments* args) {
    const Query* q = reinterpret_cast<const Query*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] != -1) continue;
      const unsigned geom = RTCHitN_geomID(args->hit, args->N, i), prim = RTCHitN_primID(args->hit, args->N, i);
      const Part& p = q->scene->parts[geom];
      const bool wanted = q->filter == Filter::Opaque ? !p.transparent : q->filter == Filter::Transparent ? p.transparent : p.caster;
      if (!wanted || std::find(q->excluded->begin(), q->excluded->end(), key(geom, prim)) != q->excluded->end()) args->valid[i] = 0;
    }
  }

  void addPart(Part part) {
    const unsigned id = unsigned(parts.size());
    RTCGeometry g = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
    size_t vertexCount, triangles;
    if (part.surface) {
      const int nu = part.cells.u, nv = part.cells.v;
      vertexCount = size_t(nu + 1) * size_t(nv + 1);
      triangles = 2 * size_t(nu) * size_t(nv);
    } else {
      vertexCount = part.mesh.vertices.size();
      triangles = part.triangles.size() / 3;
    }
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertexCount));
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), triangles));
    auto put = [&](size_t i, const glm::dvec3& p) {
      vertices[3 * i] = float(p.x), vertices[3 * i + 1] = float(p.y), vertices[3 * i + 2] = float(p.z);
    };
    if (part.surface) {
      const int nu = part.cells.u, nv = part.cells.v;
      for (int i = 0; i <= nv; ++i)
        for (int j = 0; j <= nu; ++j) put(size_t(i) * size_t(nu + 1) + size_t(j), surfaceAt(*part.surface, part.P, double(j) / nu, double(i) / nv));
      size_t t = 0;
      for (int i = 0; i < nv; ++i)
        for (int j = 0; j < nu; ++j) {
          const uint32_t a = uint32_t(i * (nu + 1) + j), b = a + 1, d = a + uint32_t(nu + 1), c = d + 1;
          for (uint32_t k : {a, b, c, a, c, d}) indices[t++] = k;  // primitive 2 * cell: (a, b, c); 2 * cell + 1: (a, c, d)
        }
    } else {
      for (size_t i = 0; i < vertexCount; ++i) put(i, glm::dvec3(part.P * glm::dvec4(glm::dvec3(part.mesh.vertices[i].position), 1.0)));
      std::copy(part.triangles.begin(), part.triangles.end(), indices);
    }
    part.vertices = vertices;
    part.indices = indices;
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(rtc, g, id);
    rtcReleaseGeometry(g);
    triangleCount += triangles;
    parts.push_back(std::move(part));
  }

  // Corner k of a surface part's triangle `prim`, as Embree has it.
  static glm::dvec3 vertexAt(const Part& part, unsigned prim, int k) {
    const float* p = part.vertices + 3 * size_t(part.indices[3 * size_t(prim) + size_t(k)]);
    return {p[0], p[1], p[2]};
  }

  // A mesh triangle's front side by its winding, through the part's normal matrix (which keeps
  // outward outward under a mirroring, as the renderer's culling does).
  static glm::dvec3 windingNormal(const Part& part, unsigned prim) {
    const uint32_t* tri = &part.triangles[3 * size_t(prim)];
    const glm::dvec3 a(part.mesh.vertices[tri[0]].position), b(part.mesh.vertices[tri[1]].position),
        c(part.mesh.vertices[tri[2]].position);
    return part.normals * glm::cross(b - a, c - a);
  }

  // The exact hit behind Embree's hit on `prim` of `part`, in eye-relative world space.
  std::optional<Hit> refine(const Part& part, unsigned prim, float b1, float b2, float t, const glm::dvec3& o,
                            const glm::dvec3& d) const {
    if (part.surface) {
      const int nu = part.cells.u;
      const unsigned cell = prim / 2;
      const double j = double(cell % unsigned(nu)), i = double(cell / unsigned(nu));
      const bool first = prim % 2 == 0;
      const double u = (j + (first ? b1 + b2 : b1)) / nu, v = (i + (first ? b2 : b1 + b2)) / part.cells.v;
      const double step = 1.5 / std::min(part.cells.u, part.cells.v);
      auto h = refineHit(*part.surface, part.domain, part.P, o, d, u, v, double(t), step);
      if (!h) return std::nullopt;
      // A ray near a silhouette enters the surface and leaves it again within a few cells, and
      // Newton may have found where it leaves: that root crosses the surface the other way from the
      // triangle. Then the entry lies on the other side of the triangle's hit: start mirrored.
      const glm::dvec3 triangleNormal = glm::cross(vertexAt(part, prim, 1) - vertexAt(part, prim, 0),
                                                   vertexAt(part, prim, 2) - vertexAt(part, prim, 0));
      const bool entering = glm::dot(triangleNormal, d) < 0;
      if ((h->crossing < 0) != entering) {
        for (double k : {1.0, 0.5, 2.0}) {
          auto other = refineHit(*part.surface, part.domain, part.P, o, d, u - k * (h->u - u), v - k * (h->v - v),
                                 double(t) - k * (h->t - double(t)), step);
          if (other && (other->crossing < 0) == entering && other->t < h->t) {
            h = other;
            break;
          }
        }
      }
      return Hit{h->t, h->position, h->normal, part.item, part.domain.wrap(h->u, h->v)};
    }
    const uint32_t* tri = &part.triangles[3 * size_t(prim)];
    const Vertex& A = part.mesh.vertices[tri[0]];
    const Vertex& B = part.mesh.vertices[tri[1]];
    const Vertex& C = part.mesh.vertices[tri[2]];
    auto world = [&](const Vertex& x) { return glm::dvec3(part.P * glm::dvec4(glm::dvec3(x.position), 1.0)); };
    const glm::dvec3 a = world(A), e1 = world(B) - a, e2 = world(C) - a;
    // Moller-Trumbore in double precision on the same triangle; Embree's float values where the
    // ray grazes it so closely that the double test is indeterminate.
    double beta = b1, gamma = b2, tt = t;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) > 0) {
      const glm::dvec3 s = o - a, q = glm::cross(s, e1);
      beta = glm::dot(s, p) / det, gamma = glm::dot(d, q) / det, tt = glm::dot(e2, q) / det;
    }
    if (!(tt > 0)) return std::nullopt;
    const double alpha = 1 - beta - gamma;
    glm::dvec3 n = alpha * glm::dvec3(A.normal) + beta * glm::dvec3(B.normal) + gamma * glm::dvec3(C.normal);
    n = part.normals * n;
    if (!(glm::length(n) > 0)) n = glm::cross(e1, e2);  // no usable vertex normals: the face's
    if (!(glm::length(n) > 0)) return std::nullopt;
    const glm::dvec2 uv = alpha * glm::dvec2(A.texcoord) + beta * glm::dvec2(B.texcoord) + gamma * glm::dvec2(C.texcoord);
    Hit hit{tt, o + tt * d, glm::normalize(n), part.item, uv};
    if (!part.mesh.colours.empty()) {
      const auto& c = part.mesh.colours;
      hit.colour = alpha * glm::dvec4(c[tri[0]]) + beta * glm::dvec4(c[tri[1]]) + gamma * glm::dvec4(c[tri[2]]);
    }
    if (!part.mesh.tangents.empty()) {  // through M itself, as the vertex stage takes it
      const auto& g = part.mesh.tangents;
      const glm::dvec3 t = alpha * glm::dvec3(g[tri[0]]) + beta * glm::dvec3(g[tri[1]]) + gamma * glm::dvec3(g[tri[2]]);
      hit.tangent = glm::dvec4(glm::dmat3(part.P) * t, g[tri[0]].w);
    }
    return hit;
  }

  // One Embree query with `excluded` passed over; nullopt on a miss, else the part, primitive and
  // the refined hit (empty where the refinement failed).
  struct Found {
    unsigned geom, prim;
    std::optional<Hit> hit;
  };
  std::optional<Found> query(const glm::dvec3& o, const glm::dvec3& d, double tMax, Filter filter,
                             const std::vector<uint64_t>& excluded) const {
    Query q;
    rtcInitIntersectContext(&q.context);
    q.context.filter = &Impl::admit;
    q.scene = this;
    q.filter = filter;
    q.excluded = &excluded;
    RTCRayHit rh{};
    rh.ray.org_x = float(o.x), rh.ray.org_y = float(o.y), rh.ray.org_z = float(o.z);
    rh.ray.dir_x = float(d.x), rh.ray.dir_y = float(d.y), rh.ray.dir_z = float(d.z);
    rh.ray.tnear = 0.0f;
    // A little past tMax in float: the refined t decides.
    rh.ray.tfar = tMax < 1e30 ? float(tMax * (1 + 1e-5)) : std::numeric_limits<float>::infinity();
    rh.ray.mask = 0xFFFFFFFFu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtc, &q.context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    const Part& part = parts[rh.hit.geomID];
    std::optional<Hit> hit = refine(part, rh.hit.primID, rh.hit.u, rh.hit.v, rh.ray.tfar, o, d);
    if (hit && (hit->t >= tMax || glm::length(hit->position - o) <= 1e-7 * part.size)) hit.reset();
    // An alpha-masked surface is not there where the mask cuts it, for any ray (the shadow maps
    // are drawn through the mask too).
    if (hit && !maskKeeps(draws[size_t(part.item)], *hit)) hit.reset();
    // The GPU culls a closed solid's back faces: seen from the eye, and in the shadow maps seen from
    // the light. So the eye sees only the faces toward it (none from inside the solid), and a
    // shadow ray is blocked only by faces toward the light (not by a solid the light is inside).
    if (hit && part.closed && filter != Filter::Transparent) {
      // A mesh's side is its triangle's winding (as the GPU culls), a surface's its normal.
      const double facing = glm::dot(part.surface ? hit->normal : windingNormal(part, rh.hit.primID), d);
      if (filter == Filter::Opaque ? facing > 0 : facing < 0) hit.reset();
    }
    return Found{rh.hit.geomID, rh.hit.primID, hit};
  }
};

TracedScene::TracedScene(const std::vector<DrawItem>& draws, const Camera& camera, uint32_t height)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.eye = glm::dvec3(camera.eye);
  s.draws = draws;
  s.rtc = rtcNewScene(device());
  rtcSetSceneFlags(s.rtc, RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  const double pixelsPerUnit = double(height) / (2.0 * std::tan(double(camera.fov) / 2.0));
  const glm::dmat4 fromWorld = glm::translate(glm::dmat4(1.0), -s.eye);
  for (size_t i = 0; i < draws.size(); ++i) {
    const DrawItem& item = draws[i];
    Impl::Part base;
    base.item = int(i);
    base.transparent = item.material.transparent();
    base.caster = item.castsShadow;
    base.closed = item.geometry->closed();
    auto addSurface = [&](std::shared_ptr<const ParamSurface> surface, const glm::dmat4& placement) {
      Impl::Part part = base;
      part.P = fromWorld * item.M * placement;
      part.normals = normalMatrix(part.P);
      part.size = std::max({glm::length(glm::dvec3(part.P[0])), glm::length(glm::dvec3(part.P[1])), glm::length(glm::dvec3(part.P[2]))});
      part.surface = std::move(surface);
      part.domain = analyzeDomain(*part.surface);
      part.cells = cellsFor(*part.surface, part.P, pixelsPerUnit, kChordPixels);
      s.addPart(std::move(part));
    };
    if (auto* one = dynamic_cast<const SurfaceGeometry*>(item.geometry.get())) {
      // The flag's grid is waved on the GPU: here the wave is the surface itself, at this frame's phase.
      if (item.wave) addSurface(std::make_shared<Flag>(item.wave->shape, item.wave->phase), glm::dmat4(1.0));
      else addSurface(one->surfacePtr(), glm::dmat4(1.0));
    } else if (auto* composite = dynamic_cast<const CompositeGeometry*>(item.geometry.get())) {
      for (const CompositeGeometry::Part& p : composite->parts()) addSurface(p.surface, glm::dmat4(p.placement));
    } else {
      Impl::Part part = base;
      part.P = fromWorld * item.M;
      part.normals = normalMatrix(part.P);
      part.size = std::max({glm::length(glm::dvec3(part.P[0])), glm::length(glm::dvec3(part.P[1])), glm::length(glm::dvec3(part.P[2]))});
      part.mesh = posedMesh(item);  // as it is, unless morphed or skinned
      const std::vector<uint32_t>& idx = part.mesh.indices;
      if (isPointsOrLines(part.mesh.topology)) continue;  // no surface: rasterized (point_line_raster.hpp)
      if (part.mesh.topology == Topology::Triangles) {
        part.triangles = idx;
      } else {  // strips separated by restarts
        size_t start = 0;
        for (size_t k = 0; k <= idx.size(); ++k) {
          if (k < idx.size() && idx[k] != MeshData::kPrimitiveRestart) continue;
          for (size_t m = start; m + 2 < k; ++m) part.triangles.insert(part.triangles.end(), {idx[m], idx[m + 1], idx[m + 2]});
          start = k + 1;
        }
      }
      if (part.triangles.empty()) continue;
      s.addPart(std::move(part));
    }
  }
  rtcCommitScene(s.rtc);
}

TracedScene::~TracedScene() {
  if (impl_ && impl_->rtc) rtcReleaseScene(impl_->rtc);
}

size_t TracedScene::triangles() const { return impl_->triangleCount; }

bool TracedScene::anyTransparent() const {
  return std::any_of(impl_->parts.begin(), impl_->parts.end(), [](const Impl::Part& p) { return p.transparent; });
}

bool TracedScene::anyCaster() const {
  return std::any_of(impl_->parts.begin(), impl_->parts.end(), [](const Impl::Part& p) { return p.caster; });
}

std::optional<Hit> TracedScene::nearest(const Ray& ray, double tMax, Filter filter) const {
  const glm::dvec3 o = ray.origin - impl_->eye;
  std::vector<uint64_t> excluded;
  for (int attempt = 0; attempt < 64; ++attempt) {
    auto found = impl_->query(o, ray.direction, tMax, filter, excluded);
    if (!found) return std::nullopt;
    if (found->hit) {
      found->hit->position += impl_->eye;
      return found->hit;
    }
    excluded.push_back(Impl::key(found->geom, found->prim));
  }
  return std::nullopt;
}

std::vector<Hit> TracedScene::transparentHits(const Ray& ray, double tMax) const {
  const glm::dvec3 o = ray.origin - impl_->eye;
  std::vector<uint64_t> excluded;
  std::vector<Hit> hits;
  for (int attempt = 0; attempt < 256; ++attempt) {
    auto found = impl_->query(o, ray.direction, tMax, Filter::Transparent, excluded);
    if (!found) break;
    excluded.push_back(Impl::key(found->geom, found->prim));
    if (!found->hit) continue;
    Hit h = *found->hit;
    h.position += impl_->eye;
    // Two triangles of one surface refine to the same point where the ray crosses their edge.
    const bool again = std::any_of(hits.begin(), hits.end(), [&](const Hit& o2) {
      return o2.item == h.item && std::abs(o2.t - h.t) <= 1e-9 * (1 + std::abs(h.t));
    });
    if (!again) hits.push_back(h);
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) { return a.t < b.t; });
  return hits;
}

}  // namespace motorka::reference
