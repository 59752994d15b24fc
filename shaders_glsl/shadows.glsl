// Shadow-map lookups. Every shadow view is one layer of a sampler2DArrayShadow with its own matrix:
// a cone light has one perspective view along its axis; a point light has one view that holds
// all its casters where they fit in one, else six 90-degree views, the faces of a cube, chosen by
// the major axis of the direction from the light. Depth is
// reversed-Z like the camera's, so a point is lit when its depth is >= the stored one. 2x2 taps
// of the comparison sampler half a texel apart, each filtered over 2x2 texels (PCF), soften the
// edge over 3x3 texels. (3x3 taps a texel apart cost 10% more of a LuxoGrandpa frame and were no
// closer to the exact shadow once the maps had several texels per pixel.) Only drawn views have a layer.

// Light i's shadow factor, 1: lit, 0: in shadow, between: the edge. `first` is its first view
// (see MOTORKA_FOR_EACH_LIGHT), `cube` whether it has six. N: the unit normal at worldPos.
float shadowFactor(uint i, uint first, bool cube, vec3 worldPos, vec3 N) {
  LightData light = frame.lights[i];
  uint face = 0u;
  if (cube) {
    // The cube face: the major axis of the direction from the light.
    vec3 d = worldPos - light.position.xyz;
    vec3 a = abs(d);
    face = (a.x >= a.y && a.x >= a.z) ? (d.x >= 0.0 ? 0u : 1u)
         : (a.y >= a.z)               ? (d.y >= 0.0 ? 2u : 3u)
                                      : (d.z >= 0.0 ? 4u : 5u);
  }
  // A cube's face is indexed per pixel (lavapipe gathers the matrix lane by lane; selecting among
  // the six matrices, each read at a constant offset, measured slower still).
  uint view = first + face;
  mat4 viewProj = frame.shadowViewProj[view];
  vec4 info = frame.shadowViewInfo[view];
  // A view that saw no caster was skipped (no layer, no clear, no draw): everything it sees is lit.
  float skipped = float(((light.shadow.w >> face) & 1u) != 0u);
  // Normal offset: the point is looked up one map texel (its world size at the point's distance,
  // info.y per unit of w) off the surface, toward the light. The rasterizer's depth bias alone
  // leaves a surface that faces the light squarely with no slope term and a bias of a few float
  // steps, which the rounding of interpolated positions exceeds (acne). (Half a texel halves the
  // XOR against the exact shadow, but lets the lamp's shade shadow its own Gouraud vertices.)
  float texel = abs((viewProj * vec4(worldPos, 1.0)).w) * info.y;
  vec3 toLight = light.position.xyz - worldPos;
  vec3 offsetN = dot(N, toLight) >= 0.0 ? N : -N;
  vec4 clip = viewProj * vec4(worldPos + offsetN * texel, 1.0);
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
  // uv scales by S / allocated, and the taps stay on the drawn texels.
  float step = frame.shadowParams.w, lit = 0.0;
  vec2 at = uv * frame.shadowParams.z;
  vec2 lo = vec2(0.5 * step), hi = vec2(frame.shadowParams.z - 0.5 * step);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 2; ++x) {
      // textureGrad works in the vertex stage too (Gouraud); the map has one level.
      vec2 tap = clamp(at + (vec2(x, y) - 0.5) * step, lo, hi);
      lit += textureGrad(shadowMaps, vec4(tap, info.x, ndc.z), vec2(0.0), vec2(0.0));
    }
  }
  return max(lit / 4.0, skipped);
}
