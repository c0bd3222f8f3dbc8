# tests: filled next
