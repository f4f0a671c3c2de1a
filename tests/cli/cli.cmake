# Cli.ManyBodyFit* run a many-body fit and a probe (about a minute in Release): the sanitizer builds
# leave them out by name (scripts/test_sanitizers.sh).
demcp_add_test(test_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_cli.cpp LIBS demcp_config LABEL cli)
# demcp fields and the plotting scripts (plot_cross_section.py, plot_paper_figures.py) on a small run.
demcp_add_test(test_fields SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_fields.cpp LIBS demcp_io demcp_util LABEL cli)
# No shell: user names and paths full of quotes, `;`, `$( )` and newlines are taken literally.
demcp_add_test(test_no_shell SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_no_shell.cpp LIBS demcp_util LABEL cli)
# Output folders claimed atomically, names kept inside results/, no result replaced without --force,
# stale temporary files removed.
demcp_add_test(test_output_files SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_output_files.cpp LIBS demcp_io LABEL cli)
# Input at fault (sizes, devices, unwritable output, damaged run folders, values outside physics): exit 2.
demcp_add_test(test_input_faults SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_input_faults.cpp LABEL cli)
# Idle threads sleep: the CPU time of `demcp bench` on 2 threads against 1 (a few seconds).
demcp_add_test(test_threads_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_threads_cli.cpp LABEL cli)
# Unload-reload: refusals of bad lists and fractions, and a resume mid-unload to the same bits.
demcp_add_test(test_unload_reload_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_unload_reload.cpp LABEL cli)
# demcp texture on synthetic frames: fibres, random orientations, the gauge section, bad input.
demcp_add_test(test_texture_cli SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_texture.cpp LIBS demcp_io demcp_crystal demcp_util LABEL cli)
# The flags every computing command shares, progress lines, --threads 1 and 2 alike on `elastic`, and
# the Python interpreter chosen by DEMCP_PYTHON and checked for numpy and matplotlib.
demcp_add_test(test_common_flags SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_common_flags.cpp LIBS demcp_util LABEL cli)
