# Tests of engine/record: file helpers, the CSV files and number formatting, run folders
# written and read back.
fleetbed_add_test(files_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/files_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(output_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/output_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(run_folder_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/run_folder_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(csv_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/csv_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(external_plan_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/external_plan_test.cpp
  LIBS fleetbed::engine)
fleetbed_add_test(huge_pages_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/record/huge_pages_test.cpp
  LIBS fleetbed::engine)
target_include_directories(huge_pages_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
