// The course's local illumination (docs/course.md, "Shading"), summed over the lights:
//   L = sum_i ka*La_i + (kd*max(N.L,0) + ks*max(N.H,0)^shine)*Le_i,  H = normalize(L + V).
// The light vector comes from the homogeneous position: wLight = Lpos.xyz*wPos.w - wPos.xyz*Lpos.w,
// so w = 0 is a directional light. No attenuation, as in the course. A light with a cone (the
// lamp) adds Le only inside it: the angle test. On the light's own housing (the shade) the test is
// replaced by "the point faces the light" (N.L > 0): the inside of the shade is lit, the outside
// is not. Where L + V = 0, H is taken as 0 (no highlight) instead of normalize(0) = NaN.
// With a texture, its colour multiplies ka and kd (the course's textured shaders), and the specular
// part by the material's tint (a metal's highlight has its base colour): so the result is split
// into the part the texture multiplies and the specular part it tints.
#include "shadows.glsl"

// The material terms lighting reads, from the draw's push constants.
struct Surface {
  vec3 ambient;  // ka * (the sum of the lights' La): the same for every point, summed on the CPU
  vec3 kd, ks;
  float shininess;
  float tint;  // how much of the specular part the texture tints (Material::specularTint)
};

Surface objectSurface() {
  return Surface(push.draw.ambient.rgb, push.draw.kd.rgb, push.draw.ks.rgb, push.draw.ks.w, push.draw.ambient.w);
}

// The texture's colour as the specular part takes it.
vec3 specularTexColor(vec3 texColor, float tint) {
  return mix(vec3(1.0), texColor, tint);
}

struct Radiance {
  vec3 modulated;  // ka*La + kd*cos*Le: multiplied by the texture colour
  vec3 specular;   // ks*cos^shine*Le
};

vec3 lightVector(vec4 lightPos, vec3 worldPos) {
  return lightPos.xyz - worldPos * lightPos.w;
}


// 1 where light i reaches the point by the angle test, else 0. On the light's housing the test is
// "faces the light" instead. Which lights test a cone and which are exempt here are
// specialization constants, so a light with neither costs nothing.
float lightReaches(uint i, vec3 worldPos, vec3 N) {
  LightData light = frame.lights[i];
  if (hasBit(kExemptLights, i)) return float(dot(N, lightVector(light.position, worldPos)) > 0.0);
  if (!hasBit(kConeLights, i)) return 1.0;
  // Selects instead of branches on the light's values (see kLightCount in bindings.glsl).
  vec3 toPoint = worldPos - light.position.xyz;
  float len = length(toPoint);
  return max(float(len == 0.0), float(dot(toPoint / max(len, 1e-30), light.cone.xyz) >= light.cone.w));
}


// v / |v|, and 0 for v = 0 (not NaN), without a select: 0 * inversesqrt(tiny) = 0.
vec3 unitOrZero(vec3 v) {
  return v * inversesqrt(max(dot(v, v), 1e-37));
}

// The unit vector toward light i (0 where a point light lies on the point). A directional light's
// is the same everywhere: the CPU normalizes it, and the specialization constant says which
// lights those are.
vec3 towardLight(uint i, vec3 worldPos) {
  vec4 p = frame.lights[i].position;
  return hasBit(kDirectionalLights, i) ? p.xyz : unitOrZero(lightVector(p, worldPos));
}

// Every light, with its shadow factor, in three loops: the renderer orders the lights so that
// those with a cube of shadow maps come first, then those with one view, then the rest, and the
// loops' bounds are specialization constants. So a light without maps pays nothing for them (one
// loop with a per-light test ran every light's lookups under a mask, lavapipe running a skipped
// branch all the same), and a single view's data are read at a constant offset. Writing the
// loops out per light instead made pipeline creation six times slower.
// A one-view light's point in its view comes interpolated from the vertex stage in the per-pixel
// modes (shadowClips, see surface.vert); a Gouraud vertex computes it where it shades.
#if defined(MOTORKA_VERTEX_SHADOWS)
#define MOTORKA_ONE_VIEW_SHADOW(i, view) shadowLookup(i, view, 0u, shadowClips[i - kCubeShadowLights])
#else
#define MOTORKA_ONE_VIEW_SHADOW(i, view) shadowFactor(i, view, false, worldPos, N)
#endif
#define MOTORKA_FOR_EACH_LIGHT(STEP)                                                          \
  for (uint i = 0u; i < kCubeShadowLights; ++i) STEP(i, shadowFactor(i, 6u * i, true, worldPos, N)); \
  for (uint i = kCubeShadowLights; i < kShadowLights; ++i)                                  \
    STEP(i, MOTORKA_ONE_VIEW_SHADOW(i, oneViewShadowView(i)));                              \
  for (uint i = kShadowLights; i < kLightCount; ++i) STEP(i, 1.0)

// One light's Blinn-Phong terms, added to r. They are weighted by 0 or 1 instead of skipped:
// lavapipe runs a skipped branch under a mask anyway, and pays for the mask as well.
void addBlinnPhong(uint i, float shadow, vec3 N, vec3 V, vec3 worldPos, Surface s, inout Radiance r) {
  // A point light lying on the surface has no direction there: L = 0 and it adds no Le (not NaN).
  vec3 L = towardLight(i, worldPos);
  vec3 H = unitOrZero(L + V);
  float cost = max(dot(N, L), 0.0);
  float cosd = max(dot(N, H), 0.0);
  if (!hasBit(kDirectionalLights, i)) cosd *= float(dot(L, L) > 0.0);  // no highlight from L = 0
  vec3 Le = frame.lights[i].Le.rgb * (lightReaches(i, worldPos, N) * shadow);
  r.modulated += s.kd * cost * Le;
  r.specular += s.ks * pow(cosd, s.shininess) * Le;
}

Radiance blinnPhong(vec3 N, vec3 V, vec3 worldPos, Surface s) {
  Radiance r = Radiance(s.ambient, vec3(0.0));
#define MOTORKA_BLINN_PHONG_STEP(i, shadow) addBlinnPhong(i, shadow, N, V, worldPos, s, r)
  MOTORKA_FOR_EACH_LIGHT(MOTORKA_BLINN_PHONG_STEP);
  return r;
}

// The course's toon shading: y = 1 where some light that emits (Le not 0), reaches the point and
// does not shadow it has N.L > 0.5, else 0.5; black where |N.V| < 0.2 (the silhouette); otherwise
// y * kd. (An ambient-only light, Le = 0, lights nothing.)
float toonLit(uint i, float shadow, vec3 N, vec3 worldPos) {
  vec3 L = towardLight(i, worldPos);
  bool emits = any(greaterThan(frame.lights[i].Le.rgb, vec3(0.0)));
  return float(emits && dot(N, L) > 0.5 && lightReaches(i, worldPos, N) > 0.5 && shadow > 0.5);
}

vec3 toon(vec3 N, vec3 V, vec3 worldPos, Surface s, vec3 texColor) {
  if (abs(dot(N, V)) < 0.2) return vec3(0.0);
  float lit = 0.0;
#define MOTORKA_TOON_STEP(i, shadow) lit = max(lit, toonLit(i, shadow, N, worldPos))
  MOTORKA_FOR_EACH_LIGHT(MOTORKA_TOON_STEP);
  return mix(0.5, 1.0, lit) * (s.kd + s.tint * s.ks) * texColor;
}

// Open surfaces are seen from both sides: turn the normal toward the viewer (compiled in only
// for their pipelines).
vec3 facing(vec3 N, vec3 V) {
  return (kTwoSided && dot(N, V) < 0.0) ? -N : N;
}
