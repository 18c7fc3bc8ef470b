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
  sign_off_table.cpp
  cmd_assess.cpp
)
# Compiled into each executable with KNEERING_CLI_DRAW = 0 or 1.
set(CLI_DUAL_SOURCES
  main.cpp
  cmd_explore.cpp
  cmd_gait.cpp
)
# Drawing: only in kneering-cli-draw.
set(CLI_DRAW_SOURCES
  cmd_render.cpp
  cmd_figures.cpp
  headless_render.cpp
  view_render.cpp
  cmd_animate.cpp
  gait_draw.cpp
  osmesa_context.cpp
  osmesa_routing.cpp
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
target_link_libraries(kneering-cli-draw PRIVATE ${OSMESA_LIBRARY} kneering_cli_light kneering::scene)
vtk_module_autoinit(TARGETS kneering-cli-draw MODULES ${VTK_LIBRARIES})
set_target_properties(kneering-cli-draw PROPERTIES ENABLE_EXPORTS ON)
kneering_warnings(kneering-cli-draw)
# kneering-cli finds it beside itself; tests and the GUI depend on both.
add_dependencies(kneering-cli kneering-cli-draw)

# Installed: the command in bin/, the drawing executable where draw_routing.cpp
# looks for it (../libexec/kneering/ relative to bin/).
install(TARGETS kneering-cli RUNTIME DESTINATION bin)
install(TARGETS kneering-cli-draw RUNTIME DESTINATION libexec/kneering)
