demcp_add_component(io
  SOURCES atomic_file.cpp vtu_writer.cpp vtu_reader.cpp csv_writer.cpp progress.cpp checkpoint.cpp
  DEPENDS demcp_util nlohmann_json::nlohmann_json)
