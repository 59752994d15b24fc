# One source per stage, one variant per interface: each mode's pipelines carry only what it needs.
# The per-pixel modes with K lights of one shadow view (K = 1 .. MOTORKA_MAX_LIGHTS): their vertex
# stage hands the fragment stage each light's looked-up point (shadows.glsl, shadowClip), exactly K
# of them, since lavapipe sets up every varying a stage declares for every triangle, used or not.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/interface.h" max_lights REGEX "^#define MOTORKA_MAX_LIGHTS [0-9]+")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" max_lights "${max_lights}")
set(vertex_shadow_variants "")
foreach(k RANGE 1 ${max_lights})
  foreach(stage vert frag)
    list(APPEND vertex_shadow_variants
      per_pixel_shadows${k}.${stage}=surface.${stage}:MOTORKA_PER_PIXEL,MOTORKA_VERTEX_SHADOWS=${k}
      per_pixel_textured_shadows${k}.${stage}=surface.${stage}:MOTORKA_PER_PIXEL,MOTORKA_TEXTURED,MOTORKA_VERTEX_SHADOWS=${k})
  endforeach()
endforeach()

motorka_add_shaders(TARGET motorka_shaders SOURCES
  depth.vert=surface.vert:MOTORKA_DEPTH_ONLY
  gouraud.vert=surface.vert:MOTORKA_GOURAUD
  gouraud_textured.vert=surface.vert:MOTORKA_GOURAUD,MOTORKA_TEXTURED
  per_pixel.vert=surface.vert:MOTORKA_PER_PIXEL
  per_pixel_textured.vert=surface.vert:MOTORKA_PER_PIXEL,MOTORKA_TEXTURED
  planar_shadow.frag=surface.frag:MOTORKA_PLANAR_SHADOW
  gouraud.frag=surface.frag:MOTORKA_GOURAUD
  gouraud_textured.frag=surface.frag:MOTORKA_GOURAUD,MOTORKA_TEXTURED
  per_pixel.frag=surface.frag:MOTORKA_PER_PIXEL
  per_pixel_textured.frag=surface.frag:MOTORKA_PER_PIXEL,MOTORKA_TEXTURED
  ${vertex_shadow_variants}
)
