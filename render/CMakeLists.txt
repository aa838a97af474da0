add_library(povtrace_render STATIC
  appearance.cpp
  area_light_jitter.cpp
  atmosphere.cpp
  camera_rays.cpp
  chi_square.cpp
  dispersion.cpp
  fake_caustics.cpp
  focal_blur.cpp
  finish_terms.cpp
  hit_order.cpp
  iridescence.cpp
  light_ray.cpp
  media.cpp
  object_index.cpp
  photon_map.cpp
  photon_tracing.cpp
  projected_light.cpp
  texture_blend.cpp
  tracer.cpp
  gamma.cpp
  jitter.cpp
  renderer.cpp
  radiosity.cpp
  radiosity_cache.cpp
  radiosity_directions.cpp
  radiosity_pretrace.cpp
)
target_include_directories(povtrace_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_render PUBLIC povtrace_scene povtrace_geometry povtrace_texture povtrace_image TBB::tbb)
