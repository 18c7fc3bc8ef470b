# Google Benchmark programs (performance targets are checked here, never in tests).
# Ring/study owner: ring solves (warm, cold, sweep, FD vs variational DC) and the studies.
foreach(b bench_ring bench_study)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE kneering::core benchmark::benchmark)
  kneering_warnings(${b})
endforeach()
# Knee owner: kinematics rows, the mean ratio quadrature, inverse dynamics.
add_executable(bench_knee bench_knee.cpp)
target_link_libraries(bench_knee PRIVATE kneering::core benchmark::benchmark)
kneering_warnings(bench_knee)
# GUI owner: drag frame rate and start-up of the window (needs an X server, e.g. xvfb-run).
if(TARGET kneering_widgets)
  add_executable(bench_gui bench_gui.cpp)
  target_link_libraries(bench_gui PRIVATE kneering::widgets benchmark::benchmark)
  target_compile_definitions(bench_gui PRIVATE KNEERING_GUI_EXE="$<TARGET_FILE:kneering>")
  add_dependencies(bench_gui kneering)
  kneering_warnings(bench_gui)
endif()
# Rendering owner: wall time of kneering-cli render / figures (one process per iteration).
if(TARGET kneering-cli)
  add_executable(bench_render bench_render.cpp)
  target_link_libraries(bench_render PRIVATE kneering::scene benchmark::benchmark)
  target_compile_definitions(bench_render PRIVATE KNEERING_CLI="$<TARGET_FILE:kneering-cli>")
  add_dependencies(bench_render kneering-cli)
  kneering_warnings(bench_render)
endif()
