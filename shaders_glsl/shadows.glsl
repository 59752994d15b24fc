// Shadow-map lookups. Every shadow view is one layer of a sampler2DArrayShadow with its own matrix:
// a cone light has one perspective view along its axis; a point light has six 90-degree views,
// the faces of a cube, chosen by the major axis of the direction from the light. Depth is
// reversed-Z like the camera's, so a point is lit when its depth is >= the stored one. 3x3 taps
// of the comparison sampler (PCF) soften the edge by about a texel.

// Which of light i's shadow views `worldPos` falls in.
uint shadowView(LightData light, vec3 worldPos) {
  if (light.shadow.y == 1u) return light.shadow.x;
  vec3 d = worldPos - light.position.xyz;
  vec3 a = abs(d);
  uint face = (a.x >= a.y && a.x >= a.z) ? (d.x >= 0.0 ? 0u : 1u)
            : (a.y >= a.z)               ? (d.y >= 0.0 ? 2u : 3u)
                                         : (d.z >= 0.0 ? 4u : 5u);
  return light.shadow.x + face;
}

// 1: lit, 0: in shadow, between: the edge. N: the surface's unit normal at worldPos.
float shadowFactor(LightData light, vec3 worldPos, vec3 N) {
  uint view = shadowView(light, worldPos);
  // A view that saw no caster was skipped (no layer, no clear, no draw): everything it sees is lit.
  float skipped = float(((light.shadow.w >> (view - light.shadow.x)) & 1u) != 0u);
  uint layer = frame.shadowLayers[view / 4u][view % 4u];
  mat4 viewProj = frame.shadowViewProj[view];
  // Normal offset: the point is looked up one map texel (its world size at the point's distance)
  // off the surface, toward the light. The rasterizer's depth bias alone leaves a surface that
  // faces the light squarely with no slope term and a bias of a few float steps, which the
  // rounding of interpolated positions exceeds (acne). (Half a texel halves the XOR against the
  // exact shadow, but lets the lamp's shade shadow its own Gouraud vertices.) Row 0 of P * V has
  // length 1 / tan(half fov).
  float w = (viewProj * vec4(worldPos, 1.0)).w;
  float tanHalf = 1.0 / length(vec3(viewProj[0][0], viewProj[1][0], viewProj[2][0]));
  float texel = 2.0 * abs(w) * tanHalf * frame.shadowParams.x;
  vec3 toLight = light.position.xyz - worldPos;
  vec3 offsetN = dot(N, toLight) >= 0.0 ? N : -N;
  vec4 clip = viewProj * vec4(worldPos + offsetN * texel, 1.0);
  float outside = light.shadow.z != 0u ? 0.0 : 1.0;  // a select: light.shadow is uniform
  if (clip.w <= 0.0) return outside;
  vec3 ndc = clip.xyz / clip.w;
  vec2 uv = ndc.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z < 0.0) return outside;
  // The frame's views fill the first S x S texels of each layer (the maps grow, never shrink):
  // uv scales by S / allocated, and the taps stay on the drawn texels.
  float step = frame.shadowParams.w, lit = 0.0;
  vec2 at = uv * frame.shadowParams.z;
  vec2 lo = vec2(0.5 * step), hi = vec2(frame.shadowParams.z - 0.5 * step);
  for (int y = -1; y <= 1; ++y) {
    for (int x = -1; x <= 1; ++x) {
      // textureGrad works in the vertex stage too (Gouraud); the map has one level.
      vec2 tap = clamp(at + vec2(x, y) * step, lo, hi);
      lit += textureGrad(shadowMaps, vec4(tap, float(layer), ndc.z), vec2(0.0), vec2(0.0));
    }
  }
  return max(lit / 9.0, skipped);
}
