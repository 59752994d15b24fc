# One source per stage, one variant per interface: each mode's pipelines carry only what it needs.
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
)
