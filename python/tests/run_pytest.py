"""Runs the Python tests for ctest: pytest on this folder, failing when nothing is collected.

pytest exits 5 when it collects no test (a renamed folder, a filter that matches nothing); ctest
would count any non-zero exit as a failure, but a wrapper that forgets it would not, so the rule
is stated here: exit 5 is a failure with a message, and every other code is passed through.
"""

import sys

import pytest

NO_TESTS_COLLECTED = 5

if __name__ == "__main__":
    folder = sys.argv[1]
    code = pytest.main(["-q", "-p", "no:cacheprovider", "--strict-markers", folder, *sys.argv[2:]])
    if code == NO_TESTS_COLLECTED:
        print(f"run_pytest: no tests collected in {folder}", file=sys.stderr)
        sys.exit(1)
    sys.exit(int(code))
