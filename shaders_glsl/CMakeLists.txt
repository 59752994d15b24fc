motorka_add_shaders(TARGET motorka_shaders SOURCES
  surface.vert
  surface.frag
)
