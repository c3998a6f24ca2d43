# skinlab-cli: the headless tool (never opens a window).
file(GLOB SKINLAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(skinlab-cli ${SKINLAB_CLI_SOURCES})
target_compile_options(skinlab-cli PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab-cli PRIVATE skinlab_io skinlab_gpu)

# skinlab: the interactive viewer (GLFW window, Dear ImGui panel), drawn by skinlab_gpu.
file(GLOB SKINLAB_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_executable(skinlab ${SKINLAB_VIEWER_SOURCES})
target_compile_options(skinlab PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab PRIVATE skinlab_io skinlab_gpu skinlab::imgui glfw skinlab::stb)
