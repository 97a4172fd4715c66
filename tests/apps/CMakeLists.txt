# tests/apps: the command line and the installed library, driven from shell scripts.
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
