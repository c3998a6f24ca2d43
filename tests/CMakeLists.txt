# Unit tests (Catch2 through ctest) and end-to-end tests of the binaries.
# --warn NoTests: a discovered name that matches no test (a ";" splits names) fails, not passes.
list(APPEND CMAKE_MODULE_PATH ${Catch2_DIR})
include(Catch)
file(GLOB SKINLAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*/*.cpp)  # mirrors core/
# The replaced operator new of the allocation tests (tests/alloc/counting_new.cpp, every
# form, so ASan sees no mismatched pair) counts for this program's no-allocation tests too.
add_executable(skinlab_core_tests ${SKINLAB_CORE_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/alloc/counting_new.cpp)
target_compile_options(skinlab_core_tests PRIVATE ${SKINLAB_WARNINGS})
# assimp and tinygltf too: tests compute references from their own reading of the files.
# skinlab_course_cat: where the build found the course's cat (CMakeLists.txt's generated header).
target_link_libraries(skinlab_core_tests PRIVATE skinlab_io skinlab_course_cat skinlab_rig assimp::assimp TinyGLTF::TinyGLTF
                      Catch2::Catch2WithMain)
add_dependencies(skinlab_core_tests skinlab-import)  # the isolated importer's helper, in libexec/skinlab/
target_compile_definitions(skinlab_core_tests PRIVATE
  SKINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKINLAB_TEST_SCRATCH="${CMAKE_BINARY_DIR}/test-scratch")
# The tests of the course's cat ([course_cat]) need its files: configured without them,
# each exits 77 (SKINLAB_SKIP_RETURN_CODE, test_course_data.hpp) and ctest reports it skipped.
set(SKINLAB_COURSE_CAT_PROPERTIES LABELS course_cat)
if(SKINLAB_TP_CAT STREQUAL "")
  list(APPEND SKINLAB_COURSE_CAT_PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT SKINLAB_SKIP_RETURN_CODE=77)
endif()
catch_discover_tests(skinlab_core_tests TEST_SPEC "~[course_cat]" EXTRA_ARGS --warn NoTests)
catch_discover_tests(skinlab_core_tests TEST_SPEC "[course_cat]" EXTRA_ARGS --warn NoTests
                     PROPERTIES ${SKINLAB_COURSE_CAT_PROPERTIES})
# The optimized skinning's AVX2 kernel, which a CPU with AVX-512 never runs otherwise.
add_test(NAME fast_skinning.without_avx512 COMMAND skinlab_core_tests "[fast_skinning]" --warn NoTests)
set_tests_properties(fast_skinning.without_avx512 PROPERTIES ENVIRONMENT "SKINLAB_NO_V4=1")

# The packed skin and its job (app/cli/packed: bench skin's), mirrored in cli/packed;
# its AVX2 kernels as the optimized skinning's.
file(GLOB SKINLAB_PACKED_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/packed/*.cpp)
add_executable(skinlab_packed_tests ${SKINLAB_PACKED_TESTS})
target_compile_options(skinlab_packed_tests PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_packed_tests PRIVATE skinlab_packed_skinning Catch2::Catch2WithMain)
catch_discover_tests(skinlab_packed_tests EXTRA_ARGS --warn NoTests)
add_test(NAME packed_skinning.without_avx512 COMMAND skinlab_packed_tests "[packed]" --warn NoTests)
set_tests_properties(packed_skinning.without_avx512 PROPERTIES ENVIRONMENT "SKINLAB_NO_V4=1")

# Allocation counting replaces the global operator new: an executable of its own.
file(GLOB SKINLAB_ALLOC_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/alloc/*.cpp)
add_executable(skinlab_alloc_tests ${SKINLAB_ALLOC_TESTS})
target_compile_options(skinlab_alloc_tests PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_alloc_tests PRIVATE skinlab_runtime skinlab_packed_skinning Catch2::Catch2WithMain)
catch_discover_tests(skinlab_alloc_tests TEST_PREFIX "alloc." EXTRA_ARGS --warn NoTests)

# A script's test name without stutter: tests/viewer/test_viewer_lesson.py is
# viewer.lesson, tests/gpu/test_render_cli.py gpu.cli.render (the prefix says the folder).
function(skinlab_script_test_name script folder out)
  get_filename_component(name ${script} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  string(REGEX REPLACE "^${folder}_" "" name ${name})
  string(REGEX REPLACE "_cli$" "" name ${name})
  set(${out} ${name} PARENT_SCOPE)
endfunction()

# The CLI, end to end: a Python script per behaviour (python3 comes with glad).
# Debian's python3, not one found first on PATH (pyenv, a virtual environment): the
# tests run on what scripts/bootstrap.sh installs (packages.installed_by_bootstrap checks).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the tests")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# The end-to-end scripts start the binaries many times: at a load of 20 on two cores
# the longest (viewer.lesson) needs about 18 minutes. Their own waits
# (five minutes each at most) say what hung; ctest's limit is only the backstop.
set(SKINLAB_SCRIPT_TIMEOUT 2400)
file(GLOB SKINLAB_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.py)
foreach(script ${SKINLAB_CLI_TESTS})
  skinlab_script_test_name(${script} cli test_name)
  add_test(NAME cli.${test_name}
           COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE_DIR:skinlab-cli>)
  set_tests_properties(cli.${test_name} PROPERTIES TIMEOUT ${SKINLAB_SCRIPT_TIMEOUT}
    ENVIRONMENT "SKINLAB_TP_CAT=${SKINLAB_TP_CAT};SKINLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
# The scripts that need the course's cat (clitest.require_course_cat: exit 77 without it).
set(SKINLAB_COURSE_CAT_SCRIPTS cli.course_cat cli.convert cli.hostile_files cli.hostile_textures)
set_tests_properties(${SKINLAB_COURSE_CAT_SCRIPTS} PROPERTIES LABELS course_cat)
if(SKINLAB_TP_CAT STREQUAL "")
  set_tests_properties(${SKINLAB_COURSE_CAT_SCRIPTS} PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The GPU renderer on an OSMesa context (no display): GPU vs CPU skinning and
# pictures, GL and shader errors; and `skinlab-cli render` / `export --skinning gpu`.
file(GLOB SKINLAB_GPU_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
# The heap-allocation counter of the core tests serves this program too.
add_executable(skinlab_gpu_tests ${SKINLAB_GPU_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/alloc/counting_new.cpp)
target_compile_options(skinlab_gpu_tests PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_gpu_tests PRIVATE skinlab_gpu skinlab_io skinlab_course_cat Catch2::Catch2WithMain)
add_dependencies(skinlab_gpu_tests skinlab-import)
target_compile_definitions(skinlab_gpu_tests PRIVATE
  SKINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKINLAB_TEST_SCRATCH="${CMAKE_BINARY_DIR}/test-scratch")
catch_discover_tests(skinlab_gpu_tests TEST_PREFIX "gpu." EXTRA_ARGS --warn NoTests)
file(GLOB SKINLAB_GPU_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/test_*.py)
foreach(script ${SKINLAB_GPU_CLI_TESTS})
  skinlab_script_test_name(${script} gpu test_name)
  add_test(NAME gpu.cli.${test_name}
           COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE_DIR:skinlab-cli>)
  set_tests_properties(gpu.cli.${test_name} PROPERTIES TIMEOUT ${SKINLAB_SCRIPT_TIMEOUT}
    ENVIRONMENT "SKINLAB_TP_CAT=${SKINLAB_TP_CAT};SKINLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/cli")
endforeach()

# The viewer's window-free logic (camera, playback controls, command line), and the
# viewer itself end to end under Xvfb.
file(GLOB SKINLAB_VIEWER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
# The viewer's state runs on an OSMesa context here (no window, no ImGui).
add_executable(skinlab_viewer_tests ${SKINLAB_VIEWER_TESTS})
target_compile_options(skinlab_viewer_tests PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_viewer_tests PRIVATE skinlab_viewer_logic Catch2::Catch2WithMain)
# test_inspector.cpp holds the inspector's text to `skinlab-cli inspect --json`'s numbers.
target_compile_definitions(skinlab_viewer_tests PRIVATE SKINLAB_CLI="$<TARGET_FILE:skinlab-cli>"
  SKINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKINLAB_TEST_SCRATCH="${CMAKE_BINARY_DIR}/test-scratch")
add_dependencies(skinlab_viewer_tests skinlab-cli)
catch_discover_tests(skinlab_viewer_tests TEST_PREFIX "viewer." EXTRA_ARGS --warn NoTests)
file(GLOB SKINLAB_VIEWER_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_*.py)
foreach(script ${SKINLAB_VIEWER_SCRIPTS})
  skinlab_script_test_name(${script} viewer test_name)
  add_test(NAME viewer.${test_name} COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE_DIR:skinlab>)
  # SKINLAB_SOURCE_DIR: the lab folders of the --lab tests (tests/lab/labtest.py).
  set_tests_properties(viewer.${test_name} PROPERTIES TIMEOUT ${SKINLAB_SCRIPT_TIMEOUT}
    ENVIRONMENT "SKINLAB_TP_CAT=${SKINLAB_TP_CAT};SKINLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/lab/solution)
    set_tests_properties(viewer.${test_name} PROPERTIES SKIP_RETURN_CODE 77)  # labtest.require_solution
  endif()
endforeach()

# Every file the build and the tests take from the system belongs to a package that
# scripts/bootstrap.sh installs or pulls in (link lines, include directories, programs,
# Python modules): a fresh machine gets them all.
add_test(NAME packages.installed_by_bootstrap
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/packages/test_packages.py ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR})

# make install's layout, installed into build/test-scratch and run from there with the
# source and build trees out of reach; its manual pages rendered by man.
add_test(NAME install.prefix
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.py ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND})
set_tests_properties(install.prefix PROPERTIES TIMEOUT ${SKINLAB_SCRIPT_TIMEOUT} ENVIRONMENT "SKINLAB_TP_CAT=${SKINLAB_TP_CAT}")

# README.md and docs/ point at what exists (links, anchors, paths), and the code's
# comments at docs sections that exist (tests/docs/test_docs_links.py): files only, fast.
add_test(NAME docs.links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_docs_links.py
                                 ${PROJECT_SOURCE_DIR})
# The figures quoted in README.md and docs/ (blocks marked `<!-- figures: ... -->`,
# scripts/doc-figures.sh regenerates them) are what the commands print now; those of
# the course's cat in a test of their own, skipped without it.
add_test(NAME docs.figures COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_doc_figures.py
                                   $<TARGET_FILE_DIR:skinlab-cli> ${PROJECT_SOURCE_DIR})
add_test(NAME docs.figures.course_cat
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_doc_figures.py
                 $<TARGET_FILE_DIR:skinlab-cli> ${PROJECT_SOURCE_DIR} --course-cat)
set_tests_properties(docs.figures docs.figures.course_cat PROPERTIES TIMEOUT ${SKINLAB_SCRIPT_TIMEOUT}
                     ENVIRONMENT "SKINLAB_TP_CAT=${SKINLAB_TP_CAT}")
set_tests_properties(docs.figures.course_cat PROPERTIES LABELS course_cat)
if(SKINLAB_TP_CAT STREQUAL "")
  set_tests_properties(docs.figures.course_cat PROPERTIES SKIP_RETURN_CODE 77)
endif()

# The fuzz targets (tests/fuzz): their replay drivers here, libFuzzer binaries in `make fuzz`.
add_subdirectory(fuzz)

# The exercise edition (lab/, docs/lab.md): the grader's checks and known mistakes,
# the lab host (building, loading, child processes), the reference; and the grader
# end to end on real copies of the lab. Tests of the teaching solution ([solution],
# and the scripts' solution parts) are skipped, saying why, only in a tree without
# lab/solution (the student edition).
file(GLOB_RECURSE SKINLAB_LAB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lab/*.cpp)
add_executable(skinlab_lab_tests ${SKINLAB_LAB_TESTS})
target_compile_options(skinlab_lab_tests PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_lab_tests PRIVATE skinlab_lab_grader Catch2::Catch2WithMain)
target_compile_definitions(skinlab_lab_tests PRIVATE SKINLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SKINLAB_TEST_SCRATCH="${CMAKE_BINARY_DIR}/test-scratch")
set(SKINLAB_LAB_SOLUTION_PROPERTIES LABELS lab)
if(NOT EXISTS ${PROJECT_SOURCE_DIR}/lab/solution)
  list(APPEND SKINLAB_LAB_SOLUTION_PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT SKINLAB_SKIP_RETURN_CODE=77)
endif()
catch_discover_tests(skinlab_lab_tests TEST_PREFIX "lab." TEST_SPEC "~[solution]" EXTRA_ARGS --warn NoTests
                     PROPERTIES LABELS lab)
catch_discover_tests(skinlab_lab_tests TEST_PREFIX "lab." TEST_SPEC "[solution]" EXTRA_ARGS --warn NoTests
                     PROPERTIES ${SKINLAB_LAB_SOLUTION_PROPERTIES})
file(GLOB SKINLAB_LAB_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lab/test_*.py)
foreach(script ${SKINLAB_LAB_SCRIPTS})
  skinlab_script_test_name(${script} lab test_name)
  add_test(NAME lab.${test_name} COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE_DIR:skinlab-cli>)
  set_tests_properties(lab.${test_name} PROPERTIES TIMEOUT ${SKINLAB_SCRIPT_TIMEOUT} LABELS lab
    ENVIRONMENT "SKINLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/lab/solution)
    set_tests_properties(lab.${test_name} PROPERTIES SKIP_RETURN_CODE 77)  # labtest.require_solution
  endif()
endforeach()
