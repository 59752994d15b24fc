// The course's local illumination (SEED.md section 4), summed over the lights:
//   L = sum_i ka*La_i + (kd*max(N.L,0) + ks*max(N.H,0)^shine)*Le_i,  H = normalize(L + V).
// The light vector comes from the homogeneous position: wLight = Lpos.xyz*wPos.w - wPos.xyz*Lpos.w,
// so w = 0 is a directional light. No attenuation, as in the course. A light with a cone (the
// lamp) adds Le only inside it: the angle test. On the light's own housing (the shade) the test is
// replaced by "the point faces the light" (N.L > 0): the inside of the shade is lit, the outside
// is not. Where L + V = 0, H is taken as 0 (no highlight) instead of normalize(0) = NaN.
// With a texture, its colour multiplies ka and kd (the course's textured shaders); so the result is
// split into the part the texture multiplies and the specular part it does not.
#include "shadows.glsl"

// The material terms lighting reads, from the draw's push constants.
struct Surface {
  vec3 ambient;  // ka * (the sum of the lights' La): the same for every point, summed on the CPU
  vec3 kd, ks;
  float shininess;
};

Surface objectSurface() {
  return Surface(push.draw.ambient.rgb, push.draw.kd.rgb, push.draw.ks.rgb, push.draw.ks.w);
}

struct Radiance {
  vec3 modulated;  // ka*La + kd*cos*Le: multiplied by the texture colour
  vec3 specular;   // ks*cos^shine*Le
};

vec3 lightVector(vec4 lightPos, vec3 worldPos) {
  return lightPos.xyz - worldPos * lightPos.w;
}

bool hasBit(uint mask, uint i) { return (mask & (1u << i)) != 0u; }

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

float lightShadow(uint i, vec3 worldPos, vec3 N) {
  return hasBit(kShadowLights, i) ? shadowFactor(frame.lights[i], worldPos, N) : 1.0;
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

// The lights' terms are weighted by 0 or 1 instead of skipped: lavapipe runs a skipped branch
// under a mask anyway, and pays for the mask as well.
Radiance blinnPhong(vec3 N, vec3 V, vec3 worldPos, Surface s) {
  Radiance r = Radiance(s.ambient, vec3(0.0));
  for (uint i = 0u; i < kLightCount; ++i) {
    LightData light = frame.lights[i];
    // A point light lying on the surface has no direction there: L = 0 and it adds no Le (not NaN).
    vec3 L = towardLight(i, worldPos);
    vec3 H = unitOrZero(L + V);
    float cost = max(dot(N, L), 0.0);
    float cosd = max(dot(N, H), 0.0);
    if (!hasBit(kDirectionalLights, i)) cosd *= float(dot(L, L) > 0.0);  // no highlight from L = 0
    vec3 Le = light.Le.rgb * (lightReaches(i, worldPos, N) * lightShadow(i, worldPos, N));
    r.modulated += s.kd * cost * Le;
    r.specular += s.ks * pow(cosd, s.shininess) * Le;
  }
  return r;
}

// The course's toon shading: y = 1 where some light that reaches the point (and does not shadow
// it) has N.L > 0.5, else
// 0.5; black where |N.V| < 0.2 (the silhouette); otherwise y * kd.
vec3 toon(vec3 N, vec3 V, vec3 worldPos, Surface s, vec3 texColor) {
  if (abs(dot(N, V)) < 0.2) return vec3(0.0);
  float y = 0.5;
  for (uint i = 0u; i < kLightCount; ++i) {
    vec3 L = towardLight(i, worldPos);
    if (dot(N, L) > 0.5 && lightReaches(i, worldPos, N) > 0.5 && lightShadow(i, worldPos, N) > 0.5) y = 1.0;
  }
  return y * s.kd * texColor;
}

// Open surfaces are seen from both sides: turn the normal toward the viewer (compiled in only
// for their pipelines).
vec3 facing(vec3 N, vec3 V) {
  return (kTwoSided && dot(N, V) < 0.0) ? -N : N;
}
