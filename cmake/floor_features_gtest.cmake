# GoogleTest for the tests, on any CMake from 3.16 on: sets FLOOR_FEATURES_GTEST and FLOOR_FEATURES_GTEST_MAIN to
# the targets to link. CMake's FindGTest names them GTest::gtest and GTest::gtest_main from 3.20 on, GTest::GTest
# and GTest::Main before (Ubuntu 20.04 and Noetic: 3.16); catkin may have made its own gtest and gtest_main already.
if(NOT TARGET GTest::gtest AND NOT TARGET gtest AND NOT TARGET GTest::GTest)
  find_package(GTest REQUIRED)
endif()
if(TARGET GTest::gtest AND TARGET GTest::gtest_main)
  set(FLOOR_FEATURES_GTEST GTest::gtest)
  set(FLOOR_FEATURES_GTEST_MAIN GTest::gtest_main)
elseif(TARGET gtest AND TARGET gtest_main)
  set(FLOOR_FEATURES_GTEST gtest)
  set(FLOOR_FEATURES_GTEST_MAIN gtest_main)
elseif(TARGET GTest::GTest AND TARGET GTest::Main)
  set(FLOOR_FEATURES_GTEST GTest::GTest)
  set(FLOOR_FEATURES_GTEST_MAIN GTest::Main)
else()
  message(FATAL_ERROR "GoogleTest found, but neither GTest::gtest + GTest::gtest_main, gtest + gtest_main nor "
                      "GTest::GTest + GTest::Main targets: install libgtest-dev, or configure with tests off")
endif()
