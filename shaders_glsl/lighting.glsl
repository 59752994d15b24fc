// Blinn-Phong exactly as the course writes it (SEED.md section 4), summed over the lights:
//   L = sum_i ( ka*La_i + (kd*max(N.L,0) + ks*max(N.H,0)^shine) * Le_i ),  H = normalize(L + V).
// The light vector comes from the homogeneous position: wLight = Lpos.xyz*wPos.w - wPos.xyz*Lpos.w,
// so w = 0 is a directional light. No attenuation, as in the course.
vec3 lightVector(vec4 lightPos, vec3 worldPos) {
  return lightPos.xyz - worldPos * lightPos.w;
}

vec3 blinnPhong(vec3 N, vec3 V, vec3 worldPos, ObjectData obj) {
  vec3 radiance = vec3(0.0);
  for (uint i = 0u; i < frame.counts.x; ++i) {
    vec3 L = normalize(lightVector(frame.lights[i].position, worldPos));
    vec3 H = normalize(L + V);
    float cost = max(dot(N, L), 0.0);
    float cosd = max(dot(N, H), 0.0);
    radiance += obj.ka.rgb * frame.lights[i].La.rgb
              + (obj.kd.rgb * cost + obj.ks.rgb * pow(cosd, obj.ks.w)) * frame.lights[i].Le.rgb;
  }
  return radiance;
}
