# Three libraries in the order of the data flow, in the spirit of ozz-animation's
# runtime/offline split (docs/code-map.md, "The core libraries"):
#   skinlab_runtime  math/ model/ anim/ skin/ analysis/  glm and threads only, no file formats
#   skinlab_io       io/  every reader and writer: the course's formats, assimp, images, OBJ, glTF
#   skinlab_rig      rig/  automatic weights (below)
# None uses OpenGL or a window.
file(GLOB SKINLAB_RUNTIME_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/math/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/anim/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/skin/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
add_library(skinlab_runtime STATIC ${SKINLAB_RUNTIME_SOURCES})
target_include_directories(skinlab_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(skinlab_runtime PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_runtime PUBLIC glm::glm Threads::Threads)

file(GLOB SKINLAB_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(skinlab_io STATIC ${SKINLAB_IO_SOURCES})
target_compile_options(skinlab_io PRIVATE ${SKINLAB_WARNINGS})
# The programs' own files, relative to the program's bin/ folder's parent, in the build
# tree as once installed (io/program_files.hpp): no path of the source or build tree.
target_compile_definitions(skinlab_io PRIVATE SKINLAB_HELPER_DIR="${SKINLAB_HELPER_DIR}"
                                              SKINLAB_DATA_DIR="${SKINLAB_DATA_DIR}")
# stb is compiled in from its headers (io/stb_image_impl.cpp says why).
target_link_libraries(skinlab_io PUBLIC skinlab_runtime
  PRIVATE skinlab::stb tinyobjloader::tinyobjloader assimp::assimp TinyGLTF::TinyGLTF)

# skinlab_rig  rig/  automatic skinning weights (bone heat, geodesic voxel binding) for a
# mesh and skeleton: the runtime's types, Eigen's sparse Cholesky; reads no files.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
file(GLOB SKINLAB_RIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rig/*.cpp)
add_library(skinlab_rig STATIC ${SKINLAB_RIG_SOURCES})
target_compile_options(skinlab_rig PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_rig PUBLIC skinlab_runtime PRIVATE Eigen3::Eigen)
