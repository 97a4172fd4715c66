icetank_add_test_suite(test_kernels
  SOURCES test_orientation.cpp test_floe_buffers.cpp
  LIBS icetank_kernels)
