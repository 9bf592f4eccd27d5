# tests for src/plot
