# fleetbed::renders — GL contexts (OSMesa, EGL), scene drawing, PNG/video writers, plots.
# Draws from plain data (scenario, plan, trace, collisions); knows nothing of Box2D.
add_library(fleetbed_renders
  src/gl_backends.cpp
  src/gl_painter.cpp
  src/text.cpp
  src/colors.cpp
  src/view.cpp
  src/scene_data.cpp
  src/scene_pictures.cpp
  src/overlay.cpp
  src/plots.cpp
  src/batch_figures.cpp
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
target_link_libraries(fleetbed_renders PUBLIC fleetbed::engine PRIVATE Threads::Threads)
# The GL contexts found at configure time (top-level CMakeLists.txt). Link order matters:
# libOSMesa must provide the gl* symbols when it is there (it and EGL share Mesa's glapi).
if(FLEETBED_HAVE_OSMESA)
  target_sources(fleetbed_renders PRIVATE src/osmesa_context.cpp)
  target_compile_definitions(fleetbed_renders PRIVATE FLEETBED_HAVE_OSMESA=1)
  target_link_libraries(fleetbed_renders PRIVATE PkgConfig::OSMESA)
endif()
if(FLEETBED_HAVE_EGL)
  target_sources(fleetbed_renders PRIVATE src/egl_context.cpp)
  target_compile_definitions(fleetbed_renders PRIVATE FLEETBED_HAVE_EGL=1)
  target_link_libraries(fleetbed_renders PRIVATE PkgConfig::EGL)
  if(NOT FLEETBED_HAVE_OSMESA)
    target_link_libraries(fleetbed_renders PRIVATE PkgConfig::GLVND_GL)
  endif()
endif()
fleetbed_warnings(fleetbed_renders)
