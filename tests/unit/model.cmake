demcp_add_test(test_model_defaults SOURCES ${CMAKE_CURRENT_LIST_DIR}/model/test_model_defaults.cpp LIBS demcp_simulation)
