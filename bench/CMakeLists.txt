# Google Benchmark programs (performance targets are checked here, never in tests).
