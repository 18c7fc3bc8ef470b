# tests/gui
