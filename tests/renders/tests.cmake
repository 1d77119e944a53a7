# Tests of the renders area.
if(TARGET fleetbed::renders)
  fleetbed_add_test(renders_scene_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/scene_render_test.cpp
    LIBS fleetbed::renders)
  target_include_directories(renders_scene_test SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  fleetbed_add_test(renders_run_render_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/run_render_test.cpp
    LIBS fleetbed::renders)
endif()
