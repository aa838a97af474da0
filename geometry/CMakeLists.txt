# Geometry: rays against shapes, inside tests and bounding boxes. The parser needs it for trace(),
# inside(), min_extent() and max_extent(); the renderer for drawing.
add_library(povtrace_geometry STATIC
  roots.cpp
  shape_hits.cpp
  container.cpp
  isosurface_hits.cpp
  intersect.cpp
  bounds.cpp
  kd_tree.cpp
  corner_weights.cpp
  statistics.cpp
)
target_include_directories(povtrace_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(povtrace_geometry PUBLIC povtrace_scene PRIVATE TBB::tbb)
