"""The one seed of every seeded search: fixed-point starts, the audit's probe points and the tests'
random points, so that every result is the same on every rerun."""

SEED = 20261213
