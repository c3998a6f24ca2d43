# The exercise edition's project side (docs/lab.md). lab/lab.hpp is the student's
# API; lab/student and lab/solution are built by the lab library's own CMake
# project (lab/library) at grading time, never by this one. Here:
#   skinlab_lab_reference  reference/  the API answered by core/
#   skinlab_lab_host       host/        building a lab folder, loading its library,
#                                       running its functions in a child process
#                                       (no ImGui: the CLI and the viewer link it)
#   skinlab_lab_grader     grader/      the questions' checks and known mistakes
file(GLOB SKINLAB_LAB_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(skinlab_lab_reference STATIC ${SKINLAB_LAB_REFERENCE_SOURCES})
target_compile_options(skinlab_lab_reference PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_lab_reference PUBLIC skinlab_runtime)

file(GLOB SKINLAB_LAB_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
add_library(skinlab_lab_host STATIC ${SKINLAB_LAB_HOST_SOURCES})
target_compile_options(skinlab_lab_host PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_lab_host PUBLIC skinlab_lab_reference skinlab_gpu skinlab_io ${CMAKE_DL_LIBS})
# How lab folders are built: this build's own tools (the system's, no path of the
# source or build tree). Where: the lab's project is found as the programs find their
# files, ROOT/share/skinlab/lab (a link to this folder in the build tree, installed by
# app/CMakeLists.txt), and built into build/lab, or the user's cache once installed
# (core/io/program_files.hpp).
target_compile_definitions(skinlab_lab_host PRIVATE
  SKINLAB_CMAKE="${CMAKE_COMMAND}"
  SKINLAB_LAB_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  SKINLAB_LAB_CXX_LAUNCHER="${CMAKE_CXX_COMPILER_LAUNCHER}")
# A program linking this exports the lab's API, for the loaded library's inner calls
# (host/inner_calls.hpp).
target_link_options(skinlab_lab_host INTERFACE "LINKER:--dynamic-list=${CMAKE_CURRENT_SOURCE_DIR}/host/exports.list")

file(GLOB SKINLAB_LAB_GRADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grader/*.cpp)
add_library(skinlab_lab_grader STATIC ${SKINLAB_LAB_GRADER_SOURCES})
target_compile_options(skinlab_lab_grader PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_lab_grader PUBLIC skinlab_lab_host)

# skinlab-lab-worker: the viewer's helper that runs a student's functions (--lab),
# each request in a child process (worker/main.cpp says why not in the viewer).
add_executable(skinlab-lab-worker ${CMAKE_CURRENT_SOURCE_DIR}/worker/main.cpp)
target_compile_options(skinlab-lab-worker PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab-lab-worker PRIVATE skinlab_lab_host)
