# kneering-cli: command line and headless renderer. libOSMesa is linked FIRST
# so that the plain gl* entry points VTK calls resolve to OSMesa, and the
# executable exports the GLX/GLEW overrides of osmesa_routing.cpp
# (../shared/PLATFORM.md). Never link this into the Qt program.
add_executable(kneering-cli
  main.cpp
  cli_common.cpp
  cmd_knee.cpp
  cmd_dynamics.cpp
  cmd_ring.cpp
  cmd_study.cpp
  cmd_sensor.cpp
  cmd_rod.cpp
  cmd_render.cpp
  cmd_figures.cpp
  headless_render.cpp
  osmesa_context.cpp
  osmesa_routing.cpp
)
target_compile_definitions(kneering-cli PRIVATE KNEERING_VERSION="${PROJECT_VERSION}")
target_link_libraries(kneering-cli PRIVATE ${OSMESA_LIBRARY} kneering::core kneering::scene CLI11::CLI11 nlohmann_json::nlohmann_json)
vtk_module_autoinit(TARGETS kneering-cli MODULES ${VTK_LIBRARIES})
set_target_properties(kneering-cli PROPERTIES ENABLE_EXPORTS ON)
kneering_warnings(kneering-cli)
