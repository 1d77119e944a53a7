# Tests of engine/record: number formatting, run files written and read back.
fleetbed_add_test(output_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/output_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(run_files_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/run_files_test.cpp LIBS fleetbed::engine)
fleetbed_add_test(csv_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/csv_test.cpp LIBS fleetbed::engine)
