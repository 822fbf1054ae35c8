cmake_minimum_required(VERSION 3.16)
project(floor_features CXX)

# Two ways to build:
#  - as a catkin package (default): the core, the nodelets, floor_tool, gtests and rostests;
#  - FLOOR_FEATURES_CORE_ONLY=ON: plain CMake, the ROS-free core and floor_tool only, its gtests with
#    FLOOR_FEATURES_TESTS=ON (the sanitizer build of the core tests; quick work on the core).
option(FLOOR_FEATURES_CORE_ONLY "Build only the ROS-free core, its tests and tools (no catkin)" OFF)
option(FLOOR_FEATURES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# The package's own code is warning-free; third-party headers come in as SYSTEM includes.
set(FLOOR_FEATURES_WARNINGS -Wall -Wextra -Werror)
if(FLOOR_FEATURES_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen's heap blocks as in the release build: Eigen takes malloc's 16-byte alignment for granted on glibc, but not
  # under ASan, whose malloc aligns as much, and then offsets its blocks by hand. The gtests linked from the catkin
  # build's objects (FLOOR_FEATURES_TEST_OBJECTS_FROM) and the sanitized libraries free each other's blocks.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

include(cmake/floor_features_dependencies.cmake)

if(NOT FLOOR_FEATURES_CORE_ONLY)
  set(FLOOR_FEATURES_CATKIN_COMPONENTS
    roscpp nodelet pluginlib std_msgs std_srvs sensor_msgs nav_msgs map_msgs geometry_msgs visualization_msgs
    diagnostic_msgs diagnostic_updater dynamic_reconfigure tf2 tf2_ros tf2_eigen camera_info_manager
    image_transport rosbag message_generation)
  find_package(catkin REQUIRED COMPONENTS ${FLOOR_FEATURES_CATKIN_COMPONENTS})
  include(cmake/catkin_parts.cmake)
endif()

# ---------------------------------------------------------------------------------------------
# The ROS-free libraries, one per part of the pipeline (src/<part>, headers in include/floor_features/<part>):
# common <- imu, calibration, classifier <- mapper <- io <- sim. Eigen and PCL, plain structs, pure functions.
set(FLOOR_FEATURES_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/include)
include(cmake/floor_features_library.cmake)
foreach(part common imu calibration classifier mapper io sim)
  add_subdirectory(src/${part})
endforeach()
set(FLOOR_FEATURES_CORE_LIBRARIES floor_features_common floor_features_imu floor_features_calibration
    floor_features_classifier floor_features_mapper floor_features_io)

# floor_tool: calibrate / classify / benchmark / fuse on files (README, The file tool).
file(GLOB FLOOR_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/floor_tool/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/common/*.cpp)
add_executable(floor_tool ${FLOOR_TOOL_SOURCES})
target_compile_options(floor_tool PRIVATE ${FLOOR_FEATURES_WARNINGS})
target_link_libraries(floor_tool PRIVATE ${FLOOR_FEATURES_CORE_LIBRARIES} nlohmann_json::nlohmann_json)

# floor_sim: renders simulator scenes to files; the catkin build adds its rosbag command.
file(GLOB FLOOR_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/floor_sim/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/tools/common/*.cpp)
add_executable(floor_sim ${FLOOR_SIM_SOURCES})
target_compile_options(floor_sim PRIVATE ${FLOOR_FEATURES_WARNINGS})
target_link_libraries(floor_sim PRIVATE floor_features_sim ${FLOOR_FEATURES_CORE_LIBRARIES})

# ---------------------------------------------------------------------------------------------
# Unit tests of the ROS-free libraries, no ROS master: one gtest binary per test/<part>/*_test.cpp. Off unless asked
# for: in the catkin build with catkin's testing (built by `make tests` only), in the core-only build with
# FLOOR_FEATURES_TESTS (the sanitizer run of `make test` turns it on).
option(FLOOR_FEATURES_TESTS "core-only build: build the core's gtests" OFF)
# The sanitizer run of `make test` builds the core's libraries again with the sanitizers, but not the tests' own code:
# set to the catkin build's directory, a core-only build links each gtest (and the test support library) from the
# object files that build compiled for it, the same sources with the same flags less the sanitizers. The
# sanitizers then watch the package's libraries, which is their purpose, and the tests compile once. Tests that
# run one of this build's tools are told its path in the environment (below), over the one compiled in.
set(FLOOR_FEATURES_TEST_OBJECTS_FROM "" CACHE PATH
    "core-only build: link the gtests from the object files of this build directory (the catkin build's)")
# into `out`: what the core-only build makes `target` of: `sources`, or the object files another build compiled
# from them for its target of that name (FLOOR_FEATURES_TEST_OBJECTS_FROM).
function(floor_features_test_inputs out target)
  set(inputs ${ARGN})
  if(FLOOR_FEATURES_TEST_OBJECTS_FROM)
    set(inputs "")
    foreach(source ${ARGN})
      file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
      set(object ${FLOOR_FEATURES_TEST_OBJECTS_FROM}/CMakeFiles/${target}.dir/${relative}.o)
      if(NOT EXISTS ${object})
        message(FATAL_ERROR "FLOOR_FEATURES_TEST_OBJECTS_FROM: no ${object}: build that directory's tests first")
      endif()
      list(APPEND inputs ${object})
    endforeach()
  endif()
  set(${out} ${inputs} PARENT_SCOPE)
endfunction()
set(FLOOR_FEATURES_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/test/data)  # the tests' and the benchmarks' frames
if(FLOOR_FEATURES_CORE_ONLY)
  set(FLOOR_FEATURES_WITH_TESTS ${FLOOR_FEATURES_TESTS})
else()
  set(FLOOR_FEATURES_WITH_TESTS ${CATKIN_ENABLE_TESTING})
endif()
if(FLOOR_FEATURES_WITH_TESTS)
  include(cmake/floor_features_gtest.cmake)
  set(FLOOR_FEATURES_CORE_TESTS "")
  foreach(part common imu calibration classifier mapper io sim tools)
    file(GLOB part_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/${part}/*_test.cpp)
    list(APPEND FLOOR_FEATURES_CORE_TESTS ${part_tests})
  endforeach()
  # The simulator renders the tests' inputs. Under the sanitizers its ray casting would take most of their time
  # (README, The two commands): there the tests take it built without them (src/sim, the last of
  # FLOOR_FEATURES_SIMS), and only the simulator's own, test/sim (and floor_sim, which simulator_drive_test runs),
  # the sanitized one.
  list(GET FLOOR_FEATURES_SIMS -1 FLOOR_FEATURES_TEST_SIM)
  file(GLOB FLOOR_FEATURES_CORE_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/support/*.cpp)
  if(FLOOR_FEATURES_CORE_TEST_SUPPORT)
    if(FLOOR_FEATURES_CORE_ONLY)
      floor_features_test_inputs(support_inputs floor_features_test_support ${FLOOR_FEATURES_CORE_TEST_SUPPORT})
    else()
      set(support_inputs ${FLOOR_FEATURES_CORE_TEST_SUPPORT})
    endif()
    list(LENGTH FLOOR_FEATURES_SIMS support_count)
    if(support_count GREATER 1 AND NOT FLOOR_FEATURES_TEST_OBJECTS_FROM)
      # Two support libraries from the sources: compiled once, into objects both take.
      add_library(floor_features_test_support_objects OBJECT ${support_inputs})
      target_compile_options(floor_features_test_support_objects PRIVATE ${FLOOR_FEATURES_WARNINGS})
      target_link_libraries(floor_features_test_support_objects PRIVATE ${FLOOR_FEATURES_TEST_SIM}
                            ${FLOOR_FEATURES_CORE_LIBRARIES} ${FLOOR_FEATURES_GTEST} yaml-cpp)
      target_include_directories(floor_features_test_support_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
      target_compile_definitions(floor_features_test_support_objects
                                 PRIVATE FLOOR_FEATURES_TEST_DATA_DIR="${FLOOR_FEATURES_TEST_DATA_DIR}")
      set(support_inputs $<TARGET_OBJECTS:floor_features_test_support_objects>)
    endif()
    foreach(support_sim ${FLOOR_FEATURES_SIMS})  # floor_features_test_support and, sanitized, ..._unchecked
      string(REPLACE floor_features_sim floor_features_test_support support ${support_sim})
      add_library(${support} STATIC ${support_inputs})
      set_target_properties(${support} PROPERTIES LINKER_LANGUAGE CXX)
      target_compile_options(${support} PRIVATE ${FLOOR_FEATURES_WARNINGS})
      target_link_libraries(${support} PUBLIC ${support_sim} ${FLOOR_FEATURES_CORE_LIBRARIES} ${FLOOR_FEATURES_GTEST}
                            PRIVATE yaml-cpp)  # real_frame_truth.cpp reads the real frames' truth files
      target_include_directories(${support} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
      target_compile_definitions(${support} PRIVATE FLOOR_FEATURES_TEST_DATA_DIR="${FLOOR_FEATURES_TEST_DATA_DIR}")
    endforeach()
  endif()

  if(FLOOR_FEATURES_CORE_ONLY)
    enable_testing()
  endif()
  set(FLOOR_FEATURES_LONG_TESTS simulator_test simulator_sensors_test classification_gravity_test simulator_drive_test
      calibration_mounts_test floor_map_drive_test calibration_test classification_scenes_test classification_cords_test
      calibration_gravity_test)
  # The long gtests run as two ctest entries in the catkin build: the gtest filter of the first half (the second runs
  # the rest), chosen so the halves take about as long (floor_map_drive_test: the five stairs drives and the person).
  set(FLOOR_FEATURES_SPLIT_TEST_floor_map_drive_test "*/stairs_*:*/person_*")
  # ctest COST of the long tests (the rest 0): their CPU seconds in the release build, so that ctest -j2 starts the
  # longest first on a fresh clone (without the CTestCostData.txt of an earlier run), the short ones filling in.
  set(FLOOR_FEATURES_TEST_COST_floor_map_drive_test 48)
  set(FLOOR_FEATURES_TEST_COST_floor_map_drive_test_a 23)
  set(FLOOR_FEATURES_TEST_COST_floor_map_drive_test_b 25)
  set(FLOOR_FEATURES_TEST_COST_calibration_mounts_test 26)
  set(FLOOR_FEATURES_TEST_COST_calibration_test 15)
  set(FLOOR_FEATURES_TEST_COST_classification_scenes_test 12)
  set(FLOOR_FEATURES_TEST_COST_classification_sensors_test 9)
  set(FLOOR_FEATURES_TEST_COST_classification_cords_test 8)
  set(FLOOR_FEATURES_TEST_COST_classification_glossy_test 5)
  set(FLOOR_FEATURES_TEST_COST_floor_tool_test 4)
  set(FLOOR_FEATURES_TEST_COST_classification_gravity_test 6)
  set(FLOOR_FEATURES_TEST_COST_simulator_sensors_test 5)
  set(FLOOR_FEATURES_TEST_COST_calibration_gravity_test 5)
  set(FLOOR_FEATURES_TEST_COST_simulator_test 4)
  set(FLOOR_FEATURES_TEST_COST_simulator_drive_test 2)
  # ctest TIMEOUT of each test, s: a few times its duration in a full run (README, Tests), so that only a hang
  # reaches it; the sanitizers slow the tests several fold.
  if(FLOOR_FEATURES_SANITIZE)
    set(FLOOR_FEATURES_TEST_TIMEOUT 300)
    set(FLOOR_FEATURES_LONG_TEST_TIMEOUT 900)
  else()
    set(FLOOR_FEATURES_TEST_TIMEOUT 60)
    set(FLOOR_FEATURES_LONG_TEST_TIMEOUT 180)
  endif()
  foreach(test_source ${FLOOR_FEATURES_CORE_TESTS})
    get_filename_component(test_name ${test_source} NAME_WE)
    # Counting heap allocations means replacing operator new, which the sanitizers' own allocator owns. The sweeps
    # (scenes, mounts, drives, sensors: test/support/sweep.h) run one case each under the sanitizers, picked by the
    # seed run_tests.sh sets, so the sanitized run reaches all their code in a fraction of the normal run's time.
    if(FLOOR_FEATURES_SANITIZE AND test_name MATCHES "_alloc_test$")
      continue()
    endif()
    if(FLOOR_FEATURES_CORE_ONLY)
      floor_features_test_inputs(test_inputs ${test_name} ${test_source})
      add_executable(${test_name} ${test_inputs})
      set_target_properties(${test_name} PROPERTIES LINKER_LANGUAGE CXX)
      add_test(NAME ${test_name} COMMAND ${test_name} --gtest_output=xml:${CMAKE_BINARY_DIR}/test_results/${test_name}.xml
               WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    elseif(DEFINED FLOOR_FEATURES_SPLIT_TEST_${test_name})
      # Two ctest entries of one binary, split by gtest filter (each its own result file): ctest -j2 runs the halves
      # on both cores. Not in the sanitizer build, where its sweep runs one case (the other half would have none).
      catkin_add_executable_with_gtest(${test_name} ${test_source} EXCLUDE_FROM_ALL)
      add_dependencies(tests ${test_name})
      set(split_filters "${FLOOR_FEATURES_SPLIT_TEST_${test_name}}" "-${FLOOR_FEATURES_SPLIT_TEST_${test_name}}")
      set(split_names ${test_name}_a ${test_name}_b)
      foreach(split_index 0 1)
        list(GET split_filters ${split_index} split_filter)
        list(GET split_names ${split_index} split_name)
        catkin_run_tests_target("gtest" ${split_name} "gtest-${split_name}.xml"
          COMMAND "$<TARGET_FILE:${test_name}> --gtest_filter=${split_filter} --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/gtest-${split_name}.xml"
          DEPENDENCIES ${test_name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
        set_tests_properties(_ctest_floor_features_gtest_${split_name} PROPERTIES
                             COST ${FLOOR_FEATURES_TEST_COST_${split_name}} TIMEOUT ${FLOOR_FEATURES_LONG_TEST_TIMEOUT})
      endforeach()
    else()
      catkin_add_gtest(${test_name} ${test_source} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
    # ctest -j2 (scripts/run_tests.sh) starts the long tests first (COST), so they run beside the short ones instead
    # of alone at the end.
    list(FIND FLOOR_FEATURES_LONG_TESTS ${test_name} long_test_index)
    if(long_test_index GREATER -1)
      set(test_timeout ${FLOOR_FEATURES_LONG_TEST_TIMEOUT})
    else()
      set(test_timeout ${FLOOR_FEATURES_TEST_TIMEOUT})
    endif()
    set(test_cost 0)
    if(DEFINED FLOOR_FEATURES_TEST_COST_${test_name})
      set(test_cost ${FLOOR_FEATURES_TEST_COST_${test_name}})
    endif()
    if(FLOOR_FEATURES_CORE_ONLY)
      set_tests_properties(${test_name} PROPERTIES TIMEOUT ${test_timeout} COST ${test_cost})
    elseif(NOT DEFINED FLOOR_FEATURES_SPLIT_TEST_${test_name})  # a split test's two entries have theirs (above)
      set_tests_properties(_ctest_floor_features_gtest_${test_name} PROPERTIES TIMEOUT ${test_timeout} COST ${test_cost})
    endif()
    target_compile_options(${test_name} PRIVATE ${FLOOR_FEATURES_WARNINGS})
    target_compile_definitions(${test_name} PRIVATE FLOOR_FEATURES_TEST_DATA_DIR="${FLOOR_FEATURES_TEST_DATA_DIR}"
                               FLOOR_FEATURES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    set(test_sim ${FLOOR_FEATURES_TEST_SIM})
    if(test_source MATCHES "/test/sim/")
      set(test_sim floor_features_sim)
    endif()
    string(REPLACE floor_features_sim floor_features_test_support test_support ${test_sim})
    target_link_libraries(${test_name} ${test_sim} ${FLOOR_FEATURES_CORE_LIBRARIES} ${test_support} ${FLOOR_FEATURES_GTEST}
                          ${FLOOR_FEATURES_GTEST_MAIN})
  endforeach()
  # floor_tool_test runs the built tool on files, simulator_drive_test floor_sim drive: this build's, whose path the
  # environment gives too (test/support/tool_path.h), for a test linked from another build's objects.
  foreach(tool_test floor_tool_test:floor_tool:FLOOR_TOOL_PATH simulator_drive_test:floor_sim:FLOOR_SIM_PATH)
    string(REPLACE ":" ";" tool_test ${tool_test})
    list(GET tool_test 0 test_name)
    list(GET tool_test 1 tool)
    list(GET tool_test 2 path_name)
    if(TARGET ${test_name})
      target_compile_definitions(${test_name} PRIVATE ${path_name}="$<TARGET_FILE:${tool}>")
      add_dependencies(${test_name} ${tool})
      if(FLOOR_FEATURES_CORE_ONLY)
        set_tests_properties(${test_name} PROPERTIES ENVIRONMENT "${path_name}=$<TARGET_FILE:${tool}>")
      endif()
    endif()
  endforeach()
  if(FLOOR_FEATURES_CORE_ONLY AND TARGET floor_tool_test)  # a core-only floor_tool reads no bags
    set_property(TEST floor_tool_test APPEND PROPERTY ENVIRONMENT FLOOR_TOOL_READS_BAGS=0)
  endif()
endif()

# Benchmarks (Google Benchmark): built, not run by the tests; see README.
find_package(benchmark QUIET)
file(GLOB FLOOR_FEATURES_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
# Not in the sanitizer build: benchmarks under ASan measure nothing, and their build costs the test command time.
if(benchmark_FOUND AND FLOOR_FEATURES_BENCHMARKS AND NOT FLOOR_FEATURES_SANITIZE)
  add_executable(floor_benchmarks ${FLOOR_FEATURES_BENCHMARKS})
  target_compile_options(floor_benchmarks PRIVATE ${FLOOR_FEATURES_WARNINGS})
  target_compile_definitions(floor_benchmarks PRIVATE FLOOR_FEATURES_TEST_DATA_DIR="${FLOOR_FEATURES_TEST_DATA_DIR}"
                             FLOOR_FEATURES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(floor_benchmarks floor_features_sim ${FLOOR_FEATURES_CORE_LIBRARIES} benchmark::benchmark)
endif()

if(NOT FLOOR_FEATURES_CORE_ONLY)
  include(cmake/catkin_targets.cmake)
endif()

include(cmake/floor_features_test_build.cmake)
