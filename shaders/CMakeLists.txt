hollow_add_shaders(TARGET hollow_shaders SOURCES
  generate_camera_rays.comp
  prepare_dispatch.comp
  intersect_closest.comp
  evaluate_materials.comp
  trace_shadow_rays.comp
  update_film.comp
  trace_test_rays.comp
  trace_guide_rays.comp)
