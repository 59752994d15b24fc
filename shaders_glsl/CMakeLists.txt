motorka_add_shaders(TARGET motorka_shaders SOURCES
  phong.vert
  phong.frag
)
