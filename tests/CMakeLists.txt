# Unit tests (Catch2 through ctest) and end-to-end tests of the binaries.
list(APPEND CMAKE_MODULE_PATH ${Catch2_DIR})
include(Catch)
file(GLOB SKINLAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(skinlab_core_tests ${SKINLAB_CORE_TESTS})
target_compile_options(skinlab_core_tests PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_core_tests PRIVATE skinlab_core Catch2::Catch2WithMain)
target_compile_definitions(skinlab_core_tests PRIVATE
  SKINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKINLAB_TP_CAT="${SKINLAB_TP_CAT}")
catch_discover_tests(skinlab_core_tests)

# The CLI, end to end: a Python script per behaviour (python3 comes with glad).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
file(GLOB SKINLAB_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.py)
foreach(script ${SKINLAB_CLI_TESTS})
  get_filename_component(test_name ${script} NAME_WE)
  add_test(NAME cli.${test_name}
           COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE_DIR:skinlab-cli>)
  set_tests_properties(cli.${test_name} PROPERTIES
    ENVIRONMENT "SKINLAB_TP_CAT=${SKINLAB_TP_CAT};SKINLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
