# SPDX-License-Identifier: Apache-2.0
"""What every part of tools/glint-farm shares: its errors and its voice."""
import sys

EXIT_FAILED, EXIT_INPUT, EXIT_NO_ENV = 1, 2, 4


class FarmError(Exception):
    """Bad input: one line, exit status 2."""


def say(*a):
    print("glint-farm:", *a, file=sys.stderr, flush=True)


def fail(message):
    say(f"error: {message}")
    return EXIT_FAILED
