# kneering-cli is two executables behind one command (main.cpp says how to add
# a command):
#  - kneering-cli: no VTK, no OSMesa; starts like a small C++ program. It execs
#    kneering-cli-draw for the commands that draw (draw_routing.*).
#  - kneering-cli-draw: every command plus the headless renderer. libOSMesa is
#    linked FIRST so that the plain gl* entry points VTK calls resolve to
#    OSMesa, and the executable exports the GLX/GLEW overrides of
#    osmesa_routing.cpp (../shared/PLATFORM.md). Never link it into the Qt
#    program.

# Commands that never draw: compiled once, used by both executables.
set(CLI_LIGHT_SOURCES
  cli_common.cpp
  output_files.cpp
  draw_routing.cpp
  cmd_knee.cpp
  cmd_dynamics.cpp
  cmd_ring.cpp
  cmd_study.cpp
  cmd_sensor.cpp
  cmd_rod.cpp
  assess_table.cpp
  explore_table.cpp
  explore_maps.cpp
  explore_shard.cpp
  explore_merge.cpp
  explore_slurm.cpp
  sign_off_table.cpp
  cmd_assess.cpp
  cli_run.cpp
  cmd_fea.cpp
)
# Compiled into each executable with KNEERING_CLI_DRAW = 0 or 1.
set(CLI_DUAL_SOURCES
  main.cpp
  cmd_explore.cpp
  cmd_merge.cpp
  cmd_gait.cpp
)
# Drawing: only in kneering-cli-draw.
set(CLI_DRAW_SOURCES
  cmd_render.cpp
  cmd_figures.cpp
  headless_render.cpp
  view_render.cpp
  cmd_animate.cpp
  frame_sink.cpp
  gait_draw.cpp
  osmesa_context.cpp
  osmesa_routing.cpp
  cmd_report.cpp
  report_pdf.cpp
  report_figures.cpp
  report_pages.cpp
  report_session.cpp
  cmd_export.cpp
  ring_surface.cpp
)

add_library(kneering_cli_light STATIC ${CLI_LIGHT_SOURCES})
target_include_directories(kneering_cli_light PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kneering_cli_light PUBLIC kneering::core CLI11::CLI11 nlohmann_json::nlohmann_json)
kneering_warnings(kneering_cli_light)

add_executable(kneering-cli ${CLI_DUAL_SOURCES})
target_compile_definitions(kneering-cli PRIVATE KNEERING_VERSION="${PROJECT_VERSION}" KNEERING_CLI_DRAW=0)
target_link_libraries(kneering-cli PRIVATE kneering_cli_light)
kneering_warnings(kneering-cli)

add_executable(kneering-cli-draw ${CLI_DUAL_SOURCES} ${CLI_DRAW_SOURCES})
target_compile_definitions(kneering-cli-draw PRIVATE KNEERING_VERSION="${PROJECT_VERSION}" KNEERING_CLI_DRAW=1)
# libpng: animate writes its frames at zlib's fastest level (frame_sink.cpp).
find_package(PNG REQUIRED)
target_link_libraries(kneering-cli-draw PRIVATE ${OSMESA_LIBRARY} kneering_cli_light kneering::scene PNG::PNG)
# report: cairo writes the PDF (as the vector figures), the GUI session of the design (kneering::state).
pkg_check_modules(CLI_CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(kneering-cli-draw PRIVATE PkgConfig::CLI_CAIRO kneering::state)
vtk_module_autoinit(TARGETS kneering-cli-draw MODULES ${VTK_LIBRARIES})
set_target_properties(kneering-cli-draw PROPERTIES ENABLE_EXPORTS ON)
kneering_warnings(kneering-cli-draw)
# kneering-cli finds it beside itself; tests and the GUI depend on both.
add_dependencies(kneering-cli kneering-cli-draw)

# The Python module (python/) runs the command line in-process: the commands
# that never draw and the dual ones as kneering-cli has them, without main()
# (cli_run.hpp), position-independent for the shared module.
if(KNEERING_BUILD_PYTHON)
  set(CLI_INPROCESS_SOURCES ${CLI_DUAL_SOURCES})
  add_library(kneering_cli_inprocess STATIC ${CLI_INPROCESS_SOURCES})
  target_compile_definitions(kneering_cli_inprocess PRIVATE KNEERING_VERSION="${PROJECT_VERSION}" KNEERING_CLI_DRAW=0
                                                            KNEERING_CLI_LIBRARY)
  target_link_libraries(kneering_cli_inprocess PUBLIC kneering_cli_light)
  set_target_properties(kneering_cli_inprocess kneering_cli_light PROPERTIES POSITION_INDEPENDENT_CODE ON)
  kneering_warnings(kneering_cli_inprocess)
endif()

# Installed: the command in bin/, the drawing executable where draw_routing.cpp
# looks for it (../libexec/kneering/ relative to bin/).
install(TARGETS kneering-cli RUNTIME DESTINATION bin)
install(TARGETS kneering-cli-draw RUNTIME DESTINATION libexec/kneering)
