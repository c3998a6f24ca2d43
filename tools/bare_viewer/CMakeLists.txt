# skinlab-bare-viewer: the floor under the viewer's start-up, built only for
# `skinlab-cli bench startup`: a GLFW window with the viewer's hints, glad, and an
# ImGui frame with one small window, nothing of Skinlab's own.
add_executable(skinlab-bare-viewer main.cpp)
target_compile_options(skinlab-bare-viewer PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab-bare-viewer PRIVATE skinlab::glad skinlab::imgui glfw)
