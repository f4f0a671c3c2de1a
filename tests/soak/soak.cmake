# The soak test: a long run through the real loop with every output, checked for memory growth.
demcp_add_test(test_soak SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_soak.cpp LIBS demcp_simulation LABEL soak)
