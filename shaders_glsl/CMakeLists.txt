# One source per stage, one variant per interface: each mode's pipelines carry only what it needs.
# The per-pixel modes with K lights of one shadow view (K = 1 .. MOTORKA_MAX_LIGHTS): their vertex
# stage hands the fragment stage each light's looked-up point (shadows.glsl, shadowClip), exactly K
# of them, since lavapipe sets up every varying a stage declares for every triangle, used or not.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/interface.h" max_lights REGEX "^#define MOTORKA_MAX_LIGHTS [0-9]+")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" max_lights "${max_lights}")
# Vertex colours (MOTORKA_VERTEX_COLOURS) double the variants: *_coloured, with and without a texture.
# Gouraud takes them in the vertex stage only, so its fragment stages stay as they are.
set(colour_vertex_variants "")
set(colour_variants
  gouraud.frag=surface.frag:MOTORKA_GOURAUD
  gouraud_textured.frag=surface.frag:MOTORKA_GOURAUD,MOTORKA_TEXTURED)
foreach(textured "" "_textured")
  foreach(coloured "" "_coloured")
    set(defines "")
    if(textured)
      string(APPEND defines ",MOTORKA_TEXTURED")
    endif()
    if(coloured)
      string(APPEND defines ",MOTORKA_VERTEX_COLOURS")
    endif()
    list(APPEND colour_vertex_variants
      gouraud${textured}${coloured}.vert=surface.vert:MOTORKA_GOURAUD${defines}
      per_pixel${textured}${coloured}.vert=surface.vert:MOTORKA_PER_PIXEL${defines})
    # A textured mesh with a normal map (MOTORKA_NORMAL_MAPPED): per pixel, its tangents too (_normal).
    set(normal_suffixes "")
    if(textured)
      set(normal_suffixes "_normal")
    endif()
    foreach(normal "" ${normal_suffixes})
      set(all "${defines}")
      if(normal)
        string(APPEND all ",MOTORKA_NORMAL_MAPPED")
        list(APPEND colour_vertex_variants per_pixel${textured}${coloured}${normal}.vert=surface.vert:MOTORKA_PER_PIXEL${all})
      endif()
      list(APPEND colour_variants per_pixel${textured}${coloured}${normal}.frag=surface.frag:MOTORKA_PER_PIXEL${all})
      foreach(k RANGE 1 ${max_lights})
        list(APPEND colour_vertex_variants
          per_pixel${textured}${coloured}${normal}_shadows${k}.vert=surface.vert:MOTORKA_PER_PIXEL${all},MOTORKA_VERTEX_SHADOWS=${k})
        list(APPEND colour_variants
          per_pixel${textured}${coloured}${normal}_shadows${k}.frag=surface.frag:MOTORKA_PER_PIXEL${all},MOTORKA_VERTEX_SHADOWS=${k})
      endforeach()
    endforeach()
  endforeach()
endforeach()
# Every colour pass's fragment stage has a twin that counts its invocations (<name>_counting.frag):
# the count's store is left out of the SPIR-V of the others, not compiled out by a constant (see
# MOTORKA_COUNT_FRAGMENTS in interface.h).
set(counting_variants "")
foreach(entry IN LISTS colour_variants)
  if(entry MATCHES "^([^=]+)\\.frag=(.+)$")
    list(APPEND counting_variants "${CMAKE_MATCH_1}_counting.frag=${CMAKE_MATCH_2},MOTORKA_COUNT_FRAGMENTS")
  endif()
endforeach()

# Alpha-masked casters cast their cut-out shadows: a depth pass and a planar shadow through the mask
# (the texture is always bound: a white texel where there is none), with or without vertex colours.
set(masked_variants "")
foreach(coloured "" "_coloured")
  set(defines "MOTORKA_ALPHA_MASKED")
  if(coloured)
    string(APPEND defines ",MOTORKA_VERTEX_COLOURS")
  endif()
  list(APPEND masked_variants
    depth_masked${coloured}.vert=surface.vert:MOTORKA_DEPTH_ONLY,${defines}
    depth_masked${coloured}.frag=surface.frag:MOTORKA_DEPTH_MASK,${defines}
    planar_shadow_masked${coloured}.frag=surface.frag:MOTORKA_PLANAR_SHADOW,${defines})
endforeach()

# <name><suffix>.vert for every vertex stage in the entries after `define`, built with it added.
function(motorka_vertex_twins out suffix define)
  set(twins "")
  foreach(entry IN LISTS ARGN)
    if(entry MATCHES "^([^=]+)\\.vert=(.+)$")
      list(APPEND twins "${CMAKE_MATCH_1}${suffix}.vert=${CMAKE_MATCH_2},${define}")
    endif()
  endforeach()
  set(${out} "${twins}" PARENT_SCOPE)
endfunction()
set(vertex_stages depth.vert=surface.vert:MOTORKA_DEPTH_ONLY ${masked_variants} ${colour_vertex_variants})
# Every vertex stage has a skinned twin (<name>_skinned.vert, MOTORKA_SKINNED) and, but for those,
# an instanced one (<name>_instanced.vert, MOTORKA_INSTANCED: per-instance data as instance-rate
# attributes, interface.h's InstanceData; skinned objects are drawn one by one). Fragment stages
# do not change.
motorka_vertex_twins(skinned_variants _skinned MOTORKA_SKINNED ${vertex_stages})
# And a morphed twin of each of those and of the skinned ones (<name>[_skinned]_morphed.vert,
# MOTORKA_MORPHED: glTF's morph targets from MOTORKA_BINDING_MORPHS; drawn one by one).
motorka_vertex_twins(morphed_variants _morphed MOTORKA_MORPHED ${vertex_stages} ${skinned_variants})
motorka_vertex_twins(instanced_variants _instanced MOTORKA_INSTANCED ${vertex_stages})

motorka_add_shaders(TARGET motorka_shaders SOURCES
  depth.vert=surface.vert:MOTORKA_DEPTH_ONLY
  ${skinned_variants}
  ${morphed_variants}
  ${instanced_variants}
  ${masked_variants}
  ${colour_vertex_variants}
  planar_shadow.frag=surface.frag:MOTORKA_PLANAR_SHADOW
  ${colour_variants}
  ${counting_variants}
)
