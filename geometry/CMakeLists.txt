# Geometry: rays against shapes, inside tests and bounding boxes. The parser needs it for trace(),
# inside(), min_extent() and max_extent(); the renderer for drawing.
add_library(povtrace_geometry STATIC
  roots.cpp
  polynomial_solver.cpp
  spline_segment.cpp
  revolution_shell.cpp
  lathe.cpp
  sor.cpp
  prism.cpp
  polynomial_surface.cpp
  blob_surface.cpp
  shape_hits.cpp
  height_field_hits.cpp
  container.cpp
  isosurface_hits.cpp
  parametric_hits.cpp
  intersect.cpp
  csg_child_boxes.cpp
  bounds.cpp
  kd_tree.cpp
  corner_weights.cpp
  statistics.cpp
  true_type_font.cpp
  text.cpp
  superellipsoid_hits.cpp
  julia_fractal_hits.cpp
  bicubic_patch_hits.cpp
  ovus_hits.cpp
  sphere_sweep_hits.cpp
  surface_uv.cpp
)
target_include_directories(povtrace_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_geometry PUBLIC povtrace_scene PRIVATE TBB::tbb)
