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

set(colour_variants
  gouraud.frag=surface.frag:MOTORKA_GOURAUD
  gouraud_textured.frag=surface.frag:MOTORKA_GOURAUD,MOTORKA_TEXTURED
  per_pixel.frag=surface.frag:MOTORKA_PER_PIXEL
  per_pixel_textured.frag=surface.frag:MOTORKA_PER_PIXEL,MOTORKA_TEXTURED
  ${vertex_shadow_variants})
# Every colour pass's fragment stage has a twin that counts its invocations (<name>_counting.frag):
# the count's store is left out of the SPIR-V of the others, not compiled out by a constant (see
# MOTORKA_COUNT_FRAGMENTS in interface.h).
set(counting_variants "")
foreach(entry IN LISTS colour_variants)
  if(entry MATCHES "^([^=]+)\\.frag=(.+)$")
    list(APPEND counting_variants "${CMAKE_MATCH_1}_counting.frag=${CMAKE_MATCH_2},MOTORKA_COUNT_FRAGMENTS")
  endif()
endforeach()

motorka_add_shaders(TARGET motorka_shaders SOURCES
  depth.vert=surface.vert:MOTORKA_DEPTH_ONLY
  gouraud.vert=surface.vert:MOTORKA_GOURAUD
  gouraud_textured.vert=surface.vert:MOTORKA_GOURAUD,MOTORKA_TEXTURED
  per_pixel.vert=surface.vert:MOTORKA_PER_PIXEL
  per_pixel_textured.vert=surface.vert:MOTORKA_PER_PIXEL,MOTORKA_TEXTURED
  planar_shadow.frag=surface.frag:MOTORKA_PLANAR_SHADOW
  ${colour_variants}
  ${counting_variants}
)
