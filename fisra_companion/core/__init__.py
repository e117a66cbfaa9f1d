"""The functional core: pure array-in/array-out equations, no I/O.

Every function here works elementwise on arrays of any shape, so the same
code steps one aircraft, N aircraft, or (encounters x aircraft) at once.
"""
