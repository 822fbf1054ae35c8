# floor_features_library(NAME SOURCES src... [DEPENDS lib...] [PRIVATE_DEPENDS lib...]): one library of the
# pipeline, from the sources its folder lists. Shared libraries are linked with --no-undefined, so a library that
# reaches a part it does not list in DEPENDS does not link: the linker keeps the pipeline's direction.
function(floor_features_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${FLOOR_FEATURES_WARNINGS})
  target_include_directories(${name} PUBLIC ${FLOOR_FEATURES_INCLUDE_DIR})
  target_include_directories(${name} SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIRS})
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(NOT FLOOR_FEATURES_SANITIZE AND NOT FLOOR_FEATURES_FUZZ)
    target_link_options(${name} PRIVATE -Wl,--no-undefined)
  endif()
endfunction()
