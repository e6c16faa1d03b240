"""Measurements that print tables; run each from the repository root as
`python -m benchmarks.NAME` (see the README's Speed section)."""
