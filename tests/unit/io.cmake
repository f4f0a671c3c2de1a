demcp_add_test(test_atomic_file SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_atomic_file.cpp LIBS demcp_io)
demcp_add_test(test_vtu_writer SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_vtu_writer.cpp LIBS demcp_io demcp_util)
demcp_add_test(test_csv_writer SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_csv_writer.cpp LIBS demcp_io)
demcp_add_test(test_json_summary SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_json_summary.cpp LIBS demcp_io)
demcp_add_test(test_progress SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_progress.cpp LIBS demcp_io)
demcp_add_test(test_plot_script SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_plot_script.cpp LIBS demcp_io demcp_util)
# The plot test finds the script through DEMCP_SOURCE_DIR (set by ctest) or, run by hand, this default.
target_compile_definitions(test_plot_script PRIVATE DEMCP_SOURCE_DIR_DEFAULT="${PROJECT_SOURCE_DIR}")
demcp_add_test(test_vtu_reader SOURCES ${CMAKE_CURRENT_LIST_DIR}/io/test_vtu_reader.cpp LIBS demcp_io)
