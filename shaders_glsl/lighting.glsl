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

// The material terms lighting reads, loaded member by member from the object's record.
struct Surface {
  vec3 ka, kd, ks;
  float shininess;
  uint exemptMask;  // bit i: light i replaces its angle test by "faces the light" (its housing)
};

Surface objectSurface() {
  return Surface(OBJECT.ka.rgb, OBJECT.kd.rgb, OBJECT.ks.rgb, OBJECT.ks.w, OBJECT.flags.x);
}

struct Radiance {
  vec3 modulated;  // ka*La + kd*cos*Le: multiplied by the texture colour
  vec3 specular;   // ks*cos^shine*Le
};

vec3 lightVector(vec4 lightPos, vec3 worldPos) {
  return lightPos.xyz - worldPos * lightPos.w;
}

bool hasBit(uint mask, uint i) { return (mask & (1u << i)) != 0u; }

bool lightReaches(uint i, vec3 worldPos, vec3 N, uint exemptMask) {
  LightData light = frame.lights[i];
  // Selects instead of branches on the light's values (see kLightCount in bindings.glsl).
  float exempt = float(hasBit(exemptMask, i));
  float facing = float(dot(N, lightVector(light.position, worldPos)) > 0.0);
  float inCone = 1.0;
  if (hasBit(kConeLights, i)) {  // a specialization constant: folded when the loop unrolls
    vec3 toPoint = worldPos - light.position.xyz;
    float len = length(toPoint);
    inCone = max(float(len == 0.0), float(dot(toPoint / max(len, 1e-30), light.cone.xyz) >= light.cone.w));
  }
  return mix(inCone, facing, exempt) > 0.5;
}

float lightShadow(uint i, vec3 worldPos, vec3 N) {
  return hasBit(kShadowLights, i) ? shadowFactor(frame.lights[i], worldPos, N) : 1.0;
}

Radiance blinnPhong(vec3 N, vec3 V, vec3 worldPos, Surface s) {
  Radiance r = Radiance(vec3(0.0), vec3(0.0));
  for (uint i = 0u; i < kLightCount; ++i) {
    LightData light = frame.lights[i];
    r.modulated += s.ka * light.La.rgb;
    vec3 toLight = lightVector(light.position, worldPos);
    // A point light lying on the surface has no direction there: it adds no Le (not NaN).
    if (dot(toLight, toLight) == 0.0 || !lightReaches(i, worldPos, N, s.exemptMask)) continue;
    vec3 L = normalize(toLight);
    vec3 halfway = L + V;
    vec3 H = halfway / max(length(halfway), 1e-30);
    float cost = max(dot(N, L), 0.0);
    float cosd = max(dot(N, H), 0.0);
    vec3 Le = light.Le.rgb * lightShadow(i, worldPos, N);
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
    vec3 toLight = lightVector(frame.lights[i].position, worldPos);
    if (dot(toLight, toLight) == 0.0 || !lightReaches(i, worldPos, N, s.exemptMask)) continue;
    vec3 L = normalize(toLight);
    if (dot(N, L) > 0.5 && lightShadow(i, worldPos, N) > 0.5) y = 1.0;
  }
  return y * s.kd * texColor;
}

// Open surfaces are seen from both sides: turn the normal toward the viewer.
vec3 facing(vec3 N, vec3 V) {
  return ((OBJECT.flags.y & MOTORKA_FLAG_TWO_SIDED) != 0u && dot(N, V) < 0.0) ? -N : N;
}
