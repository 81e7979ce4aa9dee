"""User-facing errors: the CLI prints ``error: <message>`` on one line and exits with code 2."""

import argparse
import sys


class UserError(Exception):
    """A user's mistake (bad file, field or value); the message names it and what was expected."""

    exit_code = 2


class ArgumentParser(argparse.ArgumentParser):
    """argparse, but a usage mistake is one line on stderr and exit code 2 (no usage dump)."""

    def error(self, message: str) -> None:  # noqa: D401 - argparse API
        print(f"error: {self.prog}: {message}", file=sys.stderr)
        raise SystemExit(2)


SEED_MAX = 2**31 - 1  # SUMO's --seed is a 32-bit signed integer
MAX_EPISODES = 100_000  # per source or suite: more is a typo, and the job list alone would fill memory


def int_in(lo: int, hi: int):
    """An argparse ``type`` for an integer in ``[lo, hi]``: anything else is argparse's one-line
    usage error naming the option (exit 2)."""
    def parse(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected an integer in [{lo}, {hi}], got {text!r}") from None
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"expected an integer in [{lo}, {hi}], got {v}")
        return v
    parse.__name__ = "integer"
    return parse
