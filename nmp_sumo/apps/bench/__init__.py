"""Benchmarks: each module has ``main(argv) -> int`` that prints a table and, last, one JSON line."""
