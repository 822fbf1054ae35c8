# How the tests are compiled (not what they test), included last from CMakeLists.txt: it walks the test targets the
# other files made. The tests' build is the larger half of the test command's build time, and most of a test's
# compile time at -g is spent writing debug information nobody reads: line tables only (-g1) keep the backtraces'
# and sanitizers' file:line and build the tests a third faster. FLOOR_FEATURES_TEST_FULL_DEBUG_INFO=ON gives them
# full debug information (-g) to step through one in gdb. The libraries, nodelets and tools keep the build type's own
# flags.
option(FLOOR_FEATURES_TEST_FULL_DEBUG_INFO "RelWithDebInfo: full debug information in the tests too (default -g1)" OFF)

# Precompiled headers: each test parses GoogleTest and Eigen (the ROS tests roscpp and messages too) before a line of
# its own, a quarter to a third of its compile time. One precompiled header per kind of test, built once by an object
# library of its own and reused by the tests of that kind. GCC takes a precompiled header only where the flags it was
# built with hold (-Winvalid-pch, an error under -Werror): so the library has the tests' flags but none of their own
# definitions (a test may define more than it, not less). Tests linked from another build's objects compile nothing.
option(FLOOR_FEATURES_TEST_PCH "precompile the headers the tests share (test/support/precompiled.h)" ON)
# The precompiled header of `kind` (core, ros) for `target`: made on first use.
function(floor_features_test_pch target kind)
  set(owner floor_features_test_pch_${kind})
  if(NOT TARGET ${owner})
    set(owner_source ${CMAKE_CURRENT_BINARY_DIR}/${owner}.cpp)
    if(NOT EXISTS ${owner_source})  # written once: a newer file would rebuild it at every configure
      file(WRITE ${owner_source} "// Only the precompiled header of the ${kind} tests (cmake/floor_features_test_build.cmake).\n")
    endif()
    add_library(${owner} OBJECT ${owner_source})
    target_compile_options(${owner} PRIVATE ${FLOOR_FEATURES_WARNINGS})  # -g1 below, as the tests'
    if(kind STREQUAL ros)
      target_link_libraries(${owner} PRIVATE floor_features_ros ${catkin_LIBRARIES} ${FLOOR_FEATURES_GTEST})
      target_precompile_headers(${owner} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test/rostest/support/precompiled.h)
    else()
      target_link_libraries(${owner} PRIVATE ${FLOOR_FEATURES_CORE_LIBRARIES} ${FLOOR_FEATURES_GTEST})
      target_precompile_headers(${owner} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test/support/precompiled.h)
    endif()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${owner})
endfunction()

if(FLOOR_FEATURES_TEST_PCH)
  get_property(floor_features_targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${floor_features_targets})
    if(NOT target MATCHES "(_test$|^rostest_|^floor_features_test_support)")
      continue()
    endif()
    get_target_property(target_sources ${target} SOURCES)
    set(kind "")
    foreach(source ${target_sources})
      if(source MATCHES "/test/(ros|rostest)/.*\\.cpp$")
        set(kind ros)
      elseif(source MATCHES "\\.cpp$" AND NOT kind)
        set(kind core)
      endif()
    endforeach()
    if(kind)
      floor_features_test_pch(${target} ${kind})
    endif()
  endforeach()
endif()

if(NOT FLOOR_FEATURES_TEST_FULL_DEBUG_INFO)
  get_property(floor_features_targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${floor_features_targets})
    get_target_property(target_type ${target} TYPE)
    # The tests, their support library (its object library in a sanitizer build without the catkin objects) and the
    # precompiled headers' libraries, which must have the tests' -g level.
    if(target_type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|OBJECT_LIBRARY)$"
       AND target MATCHES "(_test$|^rostest_|^floor_features_test_(support|pch_))")
      # After the build type's -g on the command line, so the last -g level, -g1, is the one that counts.
      target_compile_options(${target} PRIVATE $<$<CONFIG:RelWithDebInfo>:-g1>)
    endif()
  endforeach()
endif()
