# tests/gui (label "gui"): the Qt-free design state and sweep, and the window
# driven by QTest under Xvfb (PLATFORM.md: the offscreen platform has no OpenGL here).
kneering_add_gtest(test_design_state SOURCES test_design_state.cpp test_sweep_data.cpp
                   LIBS kneering::state LABELS gui)
kneering_add_gtest(test_gui_window
  SOURCES gui_test_main.cpp test_main_window.cpp test_session.cpp test_screenshot.cpp test_gl_host.cpp
  LIBS kneering::widgets kneering_test_support Qt6::Test
  LABELS gui
  XVFB)
target_compile_definitions(test_gui_window PRIVATE KNEERING_GUI_EXE="$<TARGET_FILE:kneering>")
add_dependencies(test_gui_window kneering)
add_dependencies(test_gui_window kneering-cli)
