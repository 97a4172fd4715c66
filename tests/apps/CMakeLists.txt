# tests/apps: the command line and the installed library, driven from shell scripts.

# Help texts, typo suggestions and progress lines (issue 17, item 6): the apps/ sources compiled in.
icetank_add_test_suite(test_command_line SOURCES test_command_line.cpp ${PROJECT_SOURCE_DIR}/apps/command_help.cpp
                       ${PROJECT_SOURCE_DIR}/apps/progress_line.cpp LIBS icetank_kernels)
# The same end to end: help on stdout with exit 0, --version, suggestions on stderr with exit 2, plain progress.
add_test(NAME cli.help_and_typos COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_help_test.sh $<TARGET_FILE:icetank>
         ${CMAKE_CURRENT_BINARY_DIR}/cli_help_work)
set_tests_properties(cli.help_and_typos PROPERTIES TIMEOUT 120)
add_test(NAME embedding.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/embedding_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(embedding.find_package PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "controller calls 40")

# icetank sweep end to end (serial, --jobs 2, array tasks, mpirun -n 2/3, failing run, restart, bad input).
add_test(NAME test_sweep_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.sh $<TARGET_FILE:icetank>
         ${PROJECT_SOURCE_DIR}/tests/data/sweep ${CMAKE_CURRENT_BINARY_DIR}/sweep_work)
set_tests_properties(test_sweep_cli PROPERTIES TIMEOUT 300)

# The browser viewer in headless Chromium (needs the npm registry once for apps/viewer/node_modules).
add_test(NAME viewer.headless_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.sh $<TARGET_FILE:icetank> ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer.headless_chromium PROPERTIES TIMEOUT 600)

# Strict numeric command-line options of every sub-command (issue 15): junk, range, overflow, --out /.
add_test(NAME cli.option_values COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_values_test.sh $<TARGET_FILE:icetank>
         ${CMAKE_CURRENT_BINARY_DIR}/cli_values_work)
set_tests_properties(cli.option_values PROPERTIES TIMEOUT 300)

# icetank view attacked on loopback (issue 15): traversal, symlinks out, long paths, idle and parallel
# clients, methods, oversized header, SIGTERM. Debian's python3, standard library only.
add_test(NAME view_server.attacks COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/view_server_test.py
         $<TARGET_FILE:icetank>)
set_tests_properties(view_server.attacks PROPERTIES TIMEOUT 120)
# `icetank check` refuses what `run` refuses (issue 15): mutated built-in scenario through --set.
add_test(NAME check_cli.refuses_what_run_refuses
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_cli_test.sh $<TARGET_FILE:icetank>)
set_tests_properties(check_cli.refuses_what_run_refuses PROPERTIES TIMEOUT 300)
# Long runs survive (issue 16): SIGKILL and restart give the uninterrupted hash and every step once; a reader
# (Debian's h5py) sees a running result grow; SIGTERM/SIGINT checkpoint and exit 143/130.
add_test(NAME checkpoint.kill_and_restart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_kill_test.py
         $<TARGET_FILE:icetank> ${CMAKE_CURRENT_BINARY_DIR}/checkpoint_work)
set_tests_properties(checkpoint.kill_and_restart PROPERTIES TIMEOUT 600)

# tools/plot_results.py (issue 17): default window first contact .. braking start, --tare, exceedance only
# with a threshold. Debian's python3 with h5py and numpy; a synthetic file, no simulation.
add_test(NAME plot_results.window_and_tare COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_results_test.py
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/plot_results_work)
set_tests_properties(plot_results.window_and_tare PROPERTIES TIMEOUT 60)

# icetank render --movie through ffmpeg, decoded by ffprobe (issue 17); skipped when ffmpeg is not installed.
add_test(NAME render.movie_ffprobe COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_movie_test.sh $<TARGET_FILE:icetank>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/render_movie_work)
set_tests_properties(render.movie_ffprobe PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# cmake --install puts the viewer page beside the binary, where the installed `icetank view` finds it (issue 17).
add_test(NAME view.installed_page COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_viewer_test.sh ${PROJECT_BINARY_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/install_viewer_work)
set_tests_properties(view.installed_page PROPERTIES TIMEOUT 300)
# The XDMF file in ParaView's own reader (issue 17): floes, vessel, tank at two times; skipped without pvpython.
add_test(NAME xdmf.paraview_reader COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_paraview_test.sh $<TARGET_FILE:icetank>
         ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/xdmf_paraview_work)
set_tests_properties(xdmf.paraview_reader PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
