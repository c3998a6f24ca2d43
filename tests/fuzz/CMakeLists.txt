# The libFuzzer targets of the project's own readers, one folder each: TARGET/fuzz_TARGET.cpp,
# TARGET/TARGET.dict (the format's keywords) and TARGET/regressions (every input that
# ever crashed or hung, committed). With SKINLAB_FUZZ (clang; `make fuzz`) each builds
# as a libFuzzer binary fuzz_TARGET; otherwise as fuzz_replay_TARGET, which
# fuzz.replay.TARGET runs on its regressions under ctest (`make test`, and sanitized
# in `make test-asan`).
set(SKINLAB_FUZZ_TARGETS course_obj skeleton animations names timeline texture model_wire)

add_library(skinlab_fuzz_input STATIC fuzz_input.cpp)
target_compile_options(skinlab_fuzz_input PRIVATE ${SKINLAB_WARNINGS})
target_include_directories(skinlab_fuzz_input PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skinlab_fuzz_input PUBLIC skinlab_io)

foreach(target ${SKINLAB_FUZZ_TARGETS})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/${target}/fuzz_${target}.cpp)
  if(SKINLAB_FUZZ)
    set(binary fuzz_${target})
    add_executable(${binary} ${source})
    target_link_options(${binary} PRIVATE -fsanitize=fuzzer)
    # The third-party parsers these two reach, instrumented with them (see the files).
    if(target STREQUAL "texture")
      target_sources(${binary} PRIVATE instrumented_stb.c)
      target_link_libraries(${binary} PRIVATE skinlab::stb)
    elseif(target STREQUAL "course_obj")
      target_sources(${binary} PRIVATE instrumented_tinyobjloader.cpp)
      target_link_libraries(${binary} PRIVATE tinyobjloader::tinyobjloader)
    endif()
  else()
    set(binary fuzz_replay_${target})
    add_executable(${binary} ${source} replay_main.cpp)
    add_test(NAME fuzz.replay.${target} COMMAND ${binary} ${CMAKE_CURRENT_SOURCE_DIR}/${target}/regressions)
    set_tests_properties(fuzz.replay.${target} PROPERTIES
      ENVIRONMENT SKINLAB_FUZZ_SCRATCH=${CMAKE_BINARY_DIR}/test-scratch/fuzz/${target})
  endif()
  target_compile_options(${binary} PRIVATE ${SKINLAB_WARNINGS})
  target_compile_definitions(${binary} PRIVATE SKINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${binary} PRIVATE skinlab_fuzz_input)
  list(APPEND SKINLAB_FUZZ_BINARIES ${binary})
endforeach()

if(SKINLAB_FUZZ)
  add_executable(skinlab_fuzz_seeds fuzz_seeds.cpp)
  target_compile_options(skinlab_fuzz_seeds PRIVATE ${SKINLAB_WARNINGS})
  target_link_libraries(skinlab_fuzz_seeds PRIVATE skinlab_io)
  add_custom_target(skinlab_fuzz_targets DEPENDS ${SKINLAB_FUZZ_BINARIES} skinlab_fuzz_seeds)
endif()
