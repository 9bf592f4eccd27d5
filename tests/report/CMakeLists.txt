# tests for src/report
