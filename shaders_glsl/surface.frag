#version 460
#extension GL_GOOGLE_include_directive : require
// Every fragment stage, one variant per interface (see surface.vert):
//   MOTORKA_PLANAR_SHADOW  the seed's ShadowShader: dark, with the planar shadow's opacity;
//   MOTORKA_DEPTH_MASK     a shadow map's alpha-masked caster: no colour, only the mask;
//   MOTORKA_ALPHA_MASKED   with either of the last two: cut by the mask as the colour pass is;
//   MOTORKA_GOURAUD        the interpolated colours;
//   MOTORKA_PER_PIXEL      Phong, NPR or pbr (kShading), shaded here;
//   MOTORKA_TEXTURED       with either of the last two: the texture's colour multiplies ka and kd;
//   MOTORKA_VERTEX_COLOURS per pixel: so does the interpolated vertex colour;
//   MOTORKA_NORMAL_MAPPED  per pixel, textured: the normal map turns the normal in its tangent frame.
// Then the material's emission is added, and the alpha is used as kAlphaMode says.
#include "bindings.glsl"

#if defined(MOTORKA_GOURAUD) && defined(MOTORKA_TEXTURED)
layout(location = 0) in vec4 gouraudModulated;
layout(location = 1) in vec3 gouraudSpecular;
#elif defined(MOTORKA_GOURAUD)
layout(location = 0) in vec4 gouraudColor;
#elif defined(MOTORKA_PER_PIXEL)
layout(location = 0) in vec3 wPos;
layout(location = 1) in vec3 wNormal;
#endif
#if defined(MOTORKA_TEXTURED) || defined(MOTORKA_ALPHA_MASKED)
layout(location = 2) in vec2 texcoord;
#endif
#if defined(MOTORKA_VERTEX_COLOURS) && (defined(MOTORKA_PER_PIXEL) || defined(MOTORKA_ALPHA_MASKED))
layout(location = 11) in vec4 vertexColour;
#endif
#if defined(MOTORKA_VERTEX_SHADOWS)
layout(location = 3) in vec4 shadowClips[MOTORKA_VERTEX_SHADOWS];  // see surface.vert
#endif
#if defined(MOTORKA_NORMAL_MAPPED)
layout(location = 12) in vec4 wTangent;  // see surface.vert
#endif
#if defined(MOTORKA_PER_PIXEL)
#include "lighting.glsl"
#include "metal_rough.glsl"
#endif

#if !defined(MOTORKA_DEPTH_MASK)
layout(location = 0) out vec4 outColor;
#endif

// The colour with its alpha as the pipeline uses it: opaque, blended, or masked (kd.a holds
// alpha / cutoff, so at least 1 passes).
vec4 finish(vec3 color, float alpha) {
#if defined(MOTORKA_TEXTURED)
  color += kEmissionMap ? emission() * texture(emissionTexture, texcoord).rgb : emission();
#else
  color += emission();
#endif
  if (kAlphaMode == MOTORKA_ALPHA_MASK) {
    if (alpha < 1.0) discard;
    return vec4(color, 1.0);
  }
  return vec4(color, kAlphaMode == MOTORKA_ALPHA_BLEND ? alpha : 1.0);
}

#if defined(MOTORKA_NORMAL_MAPPED)
// glTF's tangent-space normal: the map's (x, y, z) * 2 - 1, x and y times the scale, in the frame of
// the tangent (made orthogonal to N), the bitangent cross(N, T) times the handedness, and N. The
// same as reference/surface_shading.cpp's mappedNormal.
vec3 mappedNormal(vec3 N) {
  vec3 T = unitOrZero(wTangent.xyz - N * dot(N, wTangent.xyz));
  vec3 B = cross(N, T) * (wTangent.w < 0.0 ? -1.0 : 1.0);
  vec3 m = texture(normalTexture, texcoord).xyz * 2.0 - 1.0;
  m.xy *= abs(wTangent.w);
  vec3 turned = T * m.x + B * m.y + N * m.z;
  return dot(turned, turned) > 0.0 ? normalize(turned) : N;
}
#endif

#if defined(MOTORKA_PER_PIXEL)
// pbr: the base colour texture decoded from sRGB, times the vertex colour and the base colour
// factor; metallic and roughness times the metallic-roughness map's blue and green; the
// occlusion map's red at its strength; unlit: the base colour alone (KHR_materials_unlit).
vec3 metalRoughColour(vec3 N, vec3 V, vec4 sampled, vec4 vertexColourHere) {
  vec3 tint = srgbToLinear(sampled.rgb) * vertexColourHere.rgb;
  MetalRoughPoint p = MetalRoughPoint(push.draw.kd.rgb * tint, push.draw.ambient.a, push.draw.ks.x, 1.0);
#if defined(MOTORKA_TEXTURED)
  if (hasBit(kPbrMaps, 0u)) {
    vec4 mr = texture(metallicRoughnessTexture, texcoord);
    p.metallic *= mr.b;
    p.roughness *= mr.g;
  }
  if (hasBit(kPbrMaps, 1u)) p.occlusion = 1.0 + push.draw.ks.y * (texture(occlusionTexture, texcoord).r - 1.0);
#endif
  return mix(metalRough(N, V, wPos, p, push.draw.ambient.rgb * tint), p.base, float(push.draw.ks.w > 0.5));
}

// The linear colour plus the emission (its map decoded from sRGB), encoded to sRGB; alpha as finish's.
vec4 finishLinear(vec3 color, float alpha) {
#if defined(MOTORKA_TEXTURED)
  color += kEmissionMap ? emission() * srgbToLinear(texture(emissionTexture, texcoord).rgb) : emission();
#else
  color += emission();
#endif
  if (kAlphaMode == MOTORKA_ALPHA_MASK) {
    if (alpha < 1.0) discard;
    return vec4(linearToSrgb(color), 1.0);
  }
  return vec4(linearToSrgb(color), kAlphaMode == MOTORKA_ALPHA_BLEND ? alpha : 1.0);
}
#endif

void main() {
  // The counter's store makes depth testing happen after shading in counting pipelines, so they
  // count every rasterized fragment: what culling saves, not what early depth tests save.
#if defined(MOTORKA_COUNT_FRAGMENTS)
  atomicAdd(counters.fragments, 1u);
#endif
#if defined(MOTORKA_TEXTURED) || defined(MOTORKA_ALPHA_MASKED)
  const vec4 sampled = texture(diffuseTexture, texcoord);
#else
  const vec4 sampled = vec4(1.0);
#endif
#if defined(MOTORKA_VERTEX_COLOURS) && (defined(MOTORKA_PER_PIXEL) || defined(MOTORKA_ALPHA_MASKED))
  const vec4 vertexColourHere = vertexColour;
#else
  const vec4 vertexColourHere = vec4(1.0);
#endif
  vec4 texel = sampled * vertexColourHere;
  vec3 texColor = texel.rgb;
#if defined(MOTORKA_ALPHA_MASKED)
  if (push.draw.kd.a * texel.a < 1.0) discard;
#endif
#if defined(MOTORKA_DEPTH_MASK)
#elif defined(MOTORKA_PLANAR_SHADOW)
  outColor = vec4(0.0, 0.0, 0.0, frame.shadowParams.y);
#elif defined(MOTORKA_GOURAUD) && defined(MOTORKA_TEXTURED)
  // The specular part tinted by the texture as much as the material says (lighting.glsl's specularTexColor).
  outColor = finish(texColor * gouraudModulated.rgb + mix(vec3(1.0), texColor, push.draw.ambient.w) * gouraudSpecular,
                    gouraudModulated.a * texel.a);
#elif defined(MOTORKA_GOURAUD)
  outColor = finish(gouraudColor.rgb, gouraudColor.a);
#else
  vec3 V = normalize(frame.eye.xyz - wPos);
#if defined(MOTORKA_NORMAL_MAPPED)
  vec3 N = facing(mappedNormal(normalize(wNormal)), V);
#else
  vec3 N = facing(normalize(wNormal), V);
#endif
  Surface s = objectSurface();
  vec3 color;
  if (kShading == MOTORKA_SHADING_PBR) {
    outColor = finishLinear(metalRoughColour(N, V, sampled, vertexColourHere), push.draw.kd.a * texel.a);
    return;
  }
  if (kShading == MOTORKA_SHADING_NPR) {
    color = toon(N, V, wPos, s, texColor);
  } else {
    Radiance r = blinnPhong(N, V, wPos, s);
    color = texColor * r.modulated + specularTexColor(texColor, s.tint) * r.specular;
  }
  outColor = finish(color, push.draw.kd.a * texel.a);
#endif
}
