# skinlab_core: the skinning mathematics, models and loaders. No OpenGL, no windowing.
file(GLOB SKINLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(skinlab_core STATIC ${SKINLAB_CORE_SOURCES})
target_include_directories(skinlab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(skinlab_core PRIVATE ${SKINLAB_WARNINGS})
# The project's own cat (model "cat"), found here unless the executable has one beside it.
target_compile_definitions(skinlab_core PRIVATE SKINLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(skinlab_core PUBLIC glm::glm PRIVATE tinyobjloader::tinyobjloader assimp::assimp Threads::Threads)
