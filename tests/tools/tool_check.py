# SPDX-License-Identifier: Apache-2.0
"""What the tool tests share: a check that prints each claim with its verdict and keeps the
failures, and a loud skip (ctest's SKIP_RETURN_CODE) where a claim cannot be checked here."""
import sys

SKIP = 77
failures = []


def skip(why):
    print(f"SKIPPED: {why}", flush=True)
    sys.exit(SKIP)


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what, flush=True)
    if not cond:
        failures.append(what)
