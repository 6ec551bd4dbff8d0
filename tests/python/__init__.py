"""Unit tests of derive/ (Python unittest; sympy + mpmath only).

Run one module from the source root:

    PYTHONPATH=. python3 -m unittest -v tests.python.test_elastic

or all of them through ctest (`ctest -R '^derive\\.'`, registered by tests/python.cmake).
HB_TEST_SLOW=0 skips the fuzzed full-pipeline subsample.
"""
