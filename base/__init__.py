"""The foundation under derive/ and runtime/: where things live and what produced a result.

It imports neither layer, so both can use it without a cycle.
"""
