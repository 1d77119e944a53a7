# fleetbed::renders — OSMesa context, scene drawing, PNG/video writers, plots.
# Draws from plain data (scenario, plan, trace, collisions); knows nothing of Box2D.
add_library(fleetbed_renders
  src/osmesa_context.cpp
  src/gl_painter.cpp
  src/colors.cpp
  src/view.cpp
  src/scene_data.cpp
  src/scene_pictures.cpp
  src/overlay.cpp
  src/plots.cpp
  src/image_io.cpp
  src/png_queue.cpp
  src/video_writer.cpp
  src/run_render.cpp
)
add_library(fleetbed::renders ALIAS fleetbed_renders)
target_include_directories(fleetbed_renders
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# stb headers are third-party single-file libraries: SYSTEM keeps their warnings out.
target_include_directories(fleetbed_renders SYSTEM PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(fleetbed_renders PUBLIC fleetbed::engine PRIVATE PkgConfig::OSMESA
  Threads::Threads)
fleetbed_warnings(fleetbed_renders)
