demcp_add_test(test_config_schema SOURCES ${CMAKE_CURRENT_LIST_DIR}/config/test_config_schema.cpp LIBS demcp_config)
demcp_add_test(test_config_load SOURCES ${CMAKE_CURRENT_LIST_DIR}/config/test_config_load.cpp LIBS demcp_config)
demcp_add_test(test_config_docs SOURCES ${CMAKE_CURRENT_LIST_DIR}/config/test_config_docs.cpp LIBS demcp_config)
demcp_add_test(test_config_input_faults SOURCES ${CMAKE_CURRENT_LIST_DIR}/config/test_config_input_faults.cpp LIBS demcp_config)
