# Google Benchmark programs (performance targets are checked here, never in tests).
# Ring/study owner: ring solves (warm, cold, sweep, FD vs variational DC) and the studies.
foreach(b bench_ring bench_study)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE kneering::core benchmark::benchmark)
  kneering_warnings(${b})
endforeach()
