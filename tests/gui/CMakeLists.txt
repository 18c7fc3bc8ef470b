# tests/gui (label "gui"): the Qt-free design state, and the window driven by
# QTest under Xvfb (PLATFORM.md: the offscreen platform has no OpenGL here).
kneering_add_gtest(test_design_state SOURCES test_design_state.cpp LIBS kneering::state LABELS gui)
