demcp_add_component(util SOURCES process.cpp output_files.cpp)
