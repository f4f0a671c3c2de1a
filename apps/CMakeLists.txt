add_executable(demcp main.cpp texture_command.cpp)
target_link_libraries(demcp PRIVATE demcp_lib CLI11::CLI11)
demcp_target_options(demcp)
target_compile_definitions(demcp PRIVATE DEMCP_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
