"""The largest polynomial degree the kernels' root finder takes (runtime/roots.pxi, a buffer of
this size): derive refuses a larger RealRoot at generation time, and the build writes it into
every module as MAX_ROOT_DEGREE."""

MAX_DEGREE = 32
