// Shadow-map lookups. Every shadow view is one layer of a sampler2DArrayShadow with its own matrix:
// a cone light has one perspective view along its axis; a point light has one view that holds
// all its casters where they fit in one, else six 90-degree views, the faces of a cube, chosen by
// the major axis of the direction from the light. Depth is reversed-Z like the camera's, so a
// point is lit when its depth is >= the stored one. Per pixel, one tap of the comparison sampler
// filtered over 2x2 texels (PCF); per vertex (Gouraud), 2x2 such taps half a texel apart. With
// the half-texel normal offset below, the single tap is closer to the exact shadow than the four
// were (LuxoGrandpa at 640x480, FLIP against the ray-cast frame: 0.00140 against 0.00152 with a
// 1024 map) and costs 0.07 of a no-shadow frame less (docs/performance.md). Only drawn views
// have a layer.

// The normal offset, in map texels: the point is looked up this far off the surface, toward the
// light (see shadowClip). Per pixel, half a texel: the looked-up point lies on the very triangles
// the map rasterized, and half a texel halves the shadow's shift against the exact one. A Gouraud
// lookup is at a vertex, which lies on the true surface in front of the facets the map holds
// around it, so the lamp's shade shadowed its own vertices with half a texel: a whole one there.
#if defined(MOTORKA_PER_PIXEL)
const float kNormalOffsetTexels = 0.5;
#else
const float kNormalOffsetTexels = 1.0;
#endif

// The point looked up in view `view` of light i, in that view's clip space: worldPos moved along
// the unit normal N, toward the light, by kNormalOffsetTexels map texels (a texel's world size
// at the point's distance: info.y per unit of w). The rasterizer's depth bias alone leaves a
// surface that faces the light squarely with no slope term and a bias of a few float steps, which
// the rounding of interpolated positions exceeds (acne). Where N is the same across a triangle
// (a plane), the result is linear in worldPos, so the per-pixel modes compute it per vertex for
// views that are not a cube's face: the interpolated value is the same, and it takes two matrix
// products and the offset out of every pixel (see surface.vert).
vec4 shadowClip(uint i, uint view, vec3 worldPos, vec3 N) {
  mat4 viewProj = frame.shadowViewProj[view];
  float texel = abs((viewProj * vec4(worldPos, 1.0)).w) * frame.shadowViewInfo[view].y * kNormalOffsetTexels;
  vec3 toLight = frame.lights[i].position.xyz - worldPos;
  vec3 offsetN = dot(N, toLight) >= 0.0 ? N : -N;
  return viewProj * vec4(worldPos + offsetN * texel, 1.0);
}

// Light i's shadow factor at `clip` (shadowClip's point in view `view`, the light's face `face`):
// 1: lit, 0: in shadow, between: the edge.
float shadowLookup(uint i, uint view, uint face, vec4 clip) {
  LightData light = frame.lights[i];
  vec4 info = frame.shadowViewInfo[view];
  // A view that saw no caster was skipped (no layer, no clear, no draw): everything it sees is lit.
  float skipped = float(((light.shadow.w >> face) & 1u) != 0u);
  float outside = light.shadow.z != 0u ? 0.0 : 1.0;  // a select: light.shadow is uniform
  if (clip.w <= 0.0) return outside;
  vec3 ndc = clip.xyz / clip.w;
  // The map covers the crop (the square where casters meet what the camera sees) of the light's
  // view; crop.xy + ndc.xy * crop.z is the point in the whole view. Outside the view: `outside`;
  // inside it but outside the crop: no caster there, lit.
  vec4 crop = frame.shadowViewCrop[view];
  vec2 whole = crop.xy + ndc.xy * crop.z;
  if (any(greaterThan(abs(whole), vec2(1.0))) || ndc.z < 0.0) return outside;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  // The frame's views fill the first S x S texels of each layer (the maps grow, never shrink):
  // uv scales by S / allocated, and the taps stay on the drawn texels. textureGrad works in the
  // vertex stage too (Gouraud); the map has one level.
  float step = frame.shadowParams.w;
  vec2 at = uv * frame.shadowParams.z;
  vec2 lo = vec2(0.5 * step), hi = vec2(frame.shadowParams.z - 0.5 * step);
#if defined(MOTORKA_PER_PIXEL)
  // Per pixel, one tap of the comparison sampler, filtered over 2x2 texels (PCF).
  float lit = textureGrad(shadowMaps, vec4(clamp(at, lo, hi), info.x, ndc.z), vec2(0.0), vec2(0.0));
#else
  // Per vertex, 2x2 such taps half a texel apart, filtered over 3x3 texels: a vertex stands for
  // the triangles around it, and the softer value interpolates more like the shadow across them.
  float lit = 0.0;
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) {
      vec2 tap = clamp(at + (vec2(x, y) - 0.5) * step, lo, hi);
      lit += 0.25 * textureGrad(shadowMaps, vec4(tap, info.x, ndc.z), vec2(0.0), vec2(0.0));
    }
  }
#endif
  return max(lit, skipped);
}

// Light i's shadow factor at worldPos (N: the unit normal there). `first` is its first view (see
// MOTORKA_FOR_EACH_LIGHT), `cube` whether it has six.
float shadowFactor(uint i, uint first, bool cube, vec3 worldPos, vec3 N) {
  uint face = 0u;
  if (cube) {
    // The cube face: the major axis of the direction from the light.
    vec3 d = worldPos - frame.lights[i].position.xyz;
    vec3 a = abs(d);
    face = (a.x >= a.y && a.x >= a.z) ? (d.x >= 0.0 ? 0u : 1u)
         : (a.y >= a.z)               ? (d.y >= 0.0 ? 2u : 3u)
                                      : (d.z >= 0.0 ? 4u : 5u);
  }
  // A cube's face is indexed per pixel (lavapipe gathers the matrix lane by lane; selecting among
  // the six matrices, each read at a constant offset, measured slower still).
  uint view = first + face;
  return shadowLookup(i, view, face, shadowClip(i, view, worldPos, N));
}

// The view of light i where it has one (kCubeShadowLights <= i < kShadowLights): after the cubes'.
uint oneViewShadowView(uint i) { return 6u * kCubeShadowLights + (i - kCubeShadowLights); }
