# CLI tests: run kneering-cli as a user would, check exit codes and output.
add_library(kneering_test_support STATIC ../support/run_process.cpp)
target_include_directories(kneering_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(kneering_test_support PRIVATE KNEERING_CLI="$<TARGET_FILE:kneering-cli>")
kneering_add_gtest(test_cli_ring SOURCES test_cli_ring.cpp LIBS kneering_test_support nlohmann_json::nlohmann_json LABELS cli)
kneering_add_gtest(test_cli_study SOURCES test_cli_study.cpp LIBS kneering_test_support nlohmann_json::nlohmann_json LABELS cli)
kneering_add_gtest(test_cli_sensor SOURCES test_cli_sensor.cpp LIBS kneering_test_support nlohmann_json::nlohmann_json LABELS cli)
kneering_add_gtest(test_cli_knee SOURCES test_cli_knee.cpp LIBS kneering_test_support nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(test_cli_knee kneering-cli)
