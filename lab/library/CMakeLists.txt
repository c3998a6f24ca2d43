# The lab library: the student's lab/student (or any copy of it, LAB_DIR) built as
# one shared library, liblab.so, that the grader (skinlab-cli grade) and the viewer
# load. A CMake project of its own, configured and built by lab/host/lab_build.cpp
# into the project's build/lab/NAME-HASH (docs/lab.md). Every .cpp of LAB_DIR is
# compiled against lab/lab.hpp; new files are picked up at the next build.
cmake_minimum_required(VERSION 3.25)
project(skinlab_lab LANGUAGES CXX)

set(LAB_DIR "" CACHE PATH "The folder of the student's sources")
if(NOT IS_DIRECTORY "${LAB_DIR}")
  message(FATAL_ERROR "LAB_DIR=${LAB_DIR} is not a folder")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Debug)  # a student's code is debugged, not timed
endif()

find_package(glm REQUIRED)
file(GLOB LAB_SOURCES CONFIGURE_DEPENDS "${LAB_DIR}/*.cpp")
if(NOT LAB_SOURCES)
  message(FATAL_ERROR "${LAB_DIR}: no .cpp file to build")
endif()
add_library(lab SHARED ${LAB_SOURCES})
set_target_properties(lab PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
                                     LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
# lab.hpp, included as "lab.hpp".
target_include_directories(lab PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(lab PRIVATE glm::glm)
target_compile_options(lab PRIVATE -Wall -Wextra
  # Calls from one lab function to another go through the dynamic linker, so that the
  # grader can answer them with the reference (lab/host/inner_calls.hpp says why);
  # clang assumes otherwise unless told.
  -fsemantic-interposition)
# A function used but defined nowhere is a link error now, not a failure to load later.
target_link_options(lab PRIVATE "LINKER:--no-undefined")
