# Tests of the renders area.
if(TARGET fleetbed::renders)
  fleetbed_add_test(renders_scene_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/scene_render_test.cpp
    LIBS fleetbed::renders)
  target_include_directories(renders_scene_test SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  # OSMesa against EGL; either may be missing from the build.
  fleetbed_add_test(renders_gl_backends_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/gl_backends_test.cpp
    LIBS fleetbed::renders)
  fleetbed_add_test(renders_run_render_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/run_render_test.cpp
    LIBS fleetbed::renders)
  # VideoWriter against misbehaving stand-in encoders; one case runs `fleetbed run --video`.
  fleetbed_add_test(renders_video_writer_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/video_writer_test.cpp
    LIBS fleetbed::renders)
  if(TARGET fleetbed)
    target_compile_definitions(renders_video_writer_test PRIVATE FLEETBED_TEST_HAVE_CLI)
    add_dependencies(renders_video_writer_test fleetbed)
  endif()
  # `fleetbed render` and render_run_outputs(): needs the program and its library.
  if(TARGET fleetbed_cli)
    fleetbed_add_test(renders_render_command_test
      SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_command_test.cpp
      LIBS fleetbed_cli fleetbed::renders)
    add_dependencies(renders_render_command_test fleetbed)
    # summary.png of `fleetbed batch`: bars read back from the pixels.
    fleetbed_add_test(renders_batch_figures_test
      SOURCES ${CMAKE_CURRENT_LIST_DIR}/batch_figures_test.cpp
      LIBS fleetbed_cli fleetbed::renders)
    target_include_directories(renders_batch_figures_test SYSTEM PRIVATE ${STB_INCLUDE_DIR})
    add_dependencies(renders_batch_figures_test fleetbed)
  endif()
endif()
