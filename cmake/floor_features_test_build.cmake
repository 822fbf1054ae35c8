# How the tests are compiled (not what they test), included last from CMakeLists.txt: it walks the test targets the
# other files made. The tests' build is the larger half of the test command's build time, and most of a test's
# compile time at -g is spent writing debug information nobody reads: line tables only (-g1) keep the backtraces'
# and sanitizers' file:line and build the tests a third faster. FLOOR_FEATURES_TEST_FULL_DEBUG_INFO=ON gives them
# full debug information (-g) to step through one in gdb. The libraries, nodelets and tools keep the build type's own
# flags.
option(FLOOR_FEATURES_TEST_FULL_DEBUG_INFO "RelWithDebInfo: full debug information in the tests too (default -g1)" OFF)

if(NOT FLOOR_FEATURES_TEST_FULL_DEBUG_INFO)
  get_property(floor_features_targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${floor_features_targets})
    get_target_property(target_type ${target} TYPE)
    if((target_type STREQUAL "EXECUTABLE" OR target_type STREQUAL "STATIC_LIBRARY")
       AND target MATCHES "(_test$|^rostest_|^floor_features_test_support)")
      # After the build type's -g on the command line, so the last -g level, -g1, is the one that counts.
      target_compile_options(${target} PRIVATE $<$<CONFIG:RelWithDebInfo>:-g1>)
    endif()
  endforeach()
endif()
