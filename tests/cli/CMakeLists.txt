# CLI tests: run kneering-cli as a user would, check exit codes and output.
add_library(kneering_test_support STATIC ../support/run_process.cpp)
target_include_directories(kneering_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(kneering_test_support PRIVATE KNEERING_CLI="$<TARGET_FILE:kneering-cli>")
