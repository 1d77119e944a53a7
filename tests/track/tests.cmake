# Tests of engine/track: pure pursuit and its projection.
fleetbed_add_test(tracker_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/track/tracker_test.cpp LIBS
  fleetbed::engine)
# Pure pursuit in reverse and at cusps.
fleetbed_add_test(tracker_reverse_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/track/tracker_reverse_test.cpp LIBS fleetbed::engine)
# The rear-axle path, and the tracker closed with a kinematic bicycle.
fleetbed_add_test(tracker_path_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/track/tracker_path_test.cpp LIBS fleetbed::engine)
