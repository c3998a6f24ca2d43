# skinlab_app_common: the command-line vocabulary both programs share (app/common).
file(GLOB SKINLAB_APP_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
add_library(skinlab_app_common STATIC ${SKINLAB_APP_COMMON_SOURCES})
target_compile_options(skinlab_app_common PRIVATE ${SKINLAB_WARNINGS})
target_compile_definitions(skinlab_app_common PRIVATE SKINLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(skinlab_app_common PUBLIC skinlab_io skinlab_gpu skinlab_rig)

# skinlab-import: the isolated importer's helper (core/io/importer_process.hpp), which
# import_with_assimp starts for each assimp file: built with every program that loads models.
add_executable(skinlab-import ${CMAKE_CURRENT_SOURCE_DIR}/importer/main.cpp)
set_target_properties(skinlab-import PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SKINLAB_HELPER_DIR})
target_compile_options(skinlab-import PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab-import PRIVATE skinlab_io)
add_dependencies(skinlab_app_common skinlab-import)

# skinlab_packed_skinning: the packed skin and its job (cli/packed), which only
# `skinlab-cli bench skin` runs, beside the product's CPU path (packed_skinning.hpp says why).
file(GLOB SKINLAB_PACKED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/packed/*.cpp)
add_library(skinlab_packed_skinning STATIC ${SKINLAB_PACKED_SOURCES})
target_compile_options(skinlab_packed_skinning PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_packed_skinning PUBLIC skinlab_runtime)

# skinlab-cli: the headless tool (never opens a window).
file(GLOB SKINLAB_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(skinlab-cli ${SKINLAB_CLI_SOURCES})
target_compile_options(skinlab-cli PRIVATE ${SKINLAB_WARNINGS})
# skinlab_course_cat: bench's default model, where the build found the course's cat.
target_link_libraries(skinlab-cli PRIVATE skinlab_app_common skinlab_io skinlab_gpu skinlab_packed_skinning skinlab_course_cat
                      skinlab_rig skinlab_lab_grader)

# skinlab_viewer_logic: the viewer's window-free state and logic (app/viewer/*.cpp:
# models, playback, camera, picking, selection, lesson steps, command line), linked by
# the viewer and its tests; it runs on any current GL context (OSMesa in the tests).
# skinlab: the interactive viewer, that logic at the edge of a GLFW window and a Dear
# ImGui panel (app/viewer/ui/*.cpp: panel sections, windows, overlays, input callbacks,
# main). A file's folder decides its side; no list to keep.
file(GLOB SKINLAB_VIEWER_LOGIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_library(skinlab_viewer_logic STATIC ${SKINLAB_VIEWER_LOGIC_SOURCES})
target_compile_options(skinlab_viewer_logic PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab_viewer_logic PUBLIC skinlab_app_common skinlab_io skinlab_gpu skinlab_lab_host)
# --lab runs the student's code in this helper (lab/worker), built with the viewer.
add_dependencies(skinlab_viewer_logic skinlab-lab-worker)

# ui/allocation_counter.cpp replaces the global operator new: the executable's alone.
file(GLOB SKINLAB_VIEWER_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/ui/*.cpp)
add_executable(skinlab ${SKINLAB_VIEWER_UI_SOURCES})
target_compile_options(skinlab PRIVATE ${SKINLAB_WARNINGS})
target_link_libraries(skinlab PRIVATE skinlab_viewer_logic skinlab::imgui glfw)
# Only the shared libraries the viewer calls: not OSMesa (skinlab_gpu's off-screen
# context, for the CLI), which would load LLVM before main and keep the start-up's
# worker thread (startup_models.hpp) from reading the model while the window opens.
target_link_options(skinlab PRIVATE "LINKER:--as-needed")

# The manual pages, written at build time by the programs themselves from their option
# table (app/common/man_page.hpp): build/share/man/man1/skinlab.1 and skinlab-cli.1.
set(SKINLAB_MAN_PAGES)
foreach(program skinlab skinlab-cli)
  set(page ${CMAKE_BINARY_DIR}/${SKINLAB_MAN_DIR}/${program}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}> -DOUT=${page}
            -P ${PROJECT_SOURCE_DIR}/cmake/write_man_page.cmake
    DEPENDS ${program} ${PROJECT_SOURCE_DIR}/cmake/write_man_page.cmake
    COMMENT "Writing the manual page ${program}.1" VERBATIM)
  list(APPEND SKINLAB_MAN_PAGES ${page})
endforeach()
add_custom_target(skinlab_man_pages ALL DEPENDS ${SKINLAB_MAN_PAGES})

# make install [PREFIX=...] (cmake --install build --prefix DIR): the programs in bin/, the
# importer's helper, the project's cat and the manual pages where the programs look for
# them (core/io/program_files.hpp). The shaders are compiled into the programs.
install(TARGETS skinlab skinlab-cli RUNTIME DESTINATION bin)
install(TARGETS skinlab-import RUNTIME DESTINATION ${SKINLAB_HELPER_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/cat DESTINATION ${SKINLAB_DATA_DIR}/assets)
# skinlab-cli grade's lab project (docs/lab.md): the student's API, the lab library's
# CMake project and the stubs to copy; not the teaching solution (as the student
# edition hands none out). It builds a lab folder with the system's cmake and compiler.
install(FILES ${PROJECT_SOURCE_DIR}/lab/lab.hpp DESTINATION ${SKINLAB_DATA_DIR}/lab)
install(FILES ${PROJECT_SOURCE_DIR}/lab/library/CMakeLists.txt DESTINATION ${SKINLAB_DATA_DIR}/lab/library)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lab/student DESTINATION ${SKINLAB_DATA_DIR}/lab)
install(FILES ${SKINLAB_MAN_PAGES} DESTINATION ${SKINLAB_MAN_DIR})
