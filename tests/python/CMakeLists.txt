# tests/python: the Python module (issue 18) with Debian's python3 and numpy; built only with the module.
if(TARGET icetank_python)
  foreach(threads 1 2)
    # One working folder per thread count: t1 and t2 run at the same time and write their runs there.
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/t${threads})
    add_test(NAME python.module.t${threads} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_python_module.py
             $<TARGET_FILE:icetank> WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/t${threads})
    set_tests_properties(python.module.t${threads} PROPERTIES TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:icetank_python>;ICETANK_THREADS=${threads}")
  endforeach()
  # docs/python.md's example, run as written (its first ```python block).
  add_test(NAME python.docs_example COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_docs_example.py
           ${PROJECT_SOURCE_DIR}/docs/python.md WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.docs_example PROPERTIES TIMEOUT 300
                       ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:icetank_python>;MPLBACKEND=Agg")
endif()
