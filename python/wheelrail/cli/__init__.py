"""The `wheelrail` command line.  Each sub-command lives in a module
`cmd_<name>.py` of this package that defines `register(subparsers)`; they
are discovered here, so adding a command touches no other file.

Errors (bad arguments, bad values, errors raised by libwr) are printed as
one line on stderr and exit with status 2, without a traceback.  An
unusable -o is refused before the command computes anything; files are
written atomically (wheelrail.atomicfile)."""
import argparse
import importlib
import os
import pkgutil
import sys
import warnings

from .. import memory
from ..errors import WrError, WrWarning
from .common import check_output, printable


class UsageError(Exception):
    """Bad command-line usage (exit status 2)."""


class _Parser(argparse.ArgumentParser):
    def __init__(self, *args, **kw):
        kw.setdefault("allow_abbrev", False)  # --damper must not pass for --dampers
        super().__init__(*args, **kw)

    def error(self, message):  # one line, no usage dump
        raise UsageError(f"{self.prog}: {message}")

    def _get_values(self, action, arg_strings):
        # argparse (3.11) turns "--bay=--" into bay = [] without calling the type
        if action.nargs is None and action.option_strings and arg_strings == ["--"]:
            self.error(f"argument {'/'.join(action.option_strings)}: expected one value, "
                       "got '--'")
        return super()._get_values(action, arg_strings)


def _memory_limit(text):
    """--memory-limit: checked now; exported so that worker processes see it too."""
    try:
        memory.set_memory_limit(memory.parse_size(text, "--memory-limit"))
    except WrError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    os.environ[memory.ENV] = text
    return text


def build_parser():
    parser = _Parser(prog="wheelrail", description="Wheel-rail vertical dynamics (libwr).")
    parser.add_argument("--memory-limit", metavar="SIZE", type=_memory_limit, default=None,
                        help="refuse requests estimated above SIZE (bytes, 512M, 8G, 80%%; 0 = "
                             f"no limit; default ${memory.ENV} or half the physical memory)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda m: m.name):
        if info.name.startswith("cmd_"):
            importlib.import_module(f"{__name__}.{info.name}").register(sub)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    """A warning as one escaped line, without the source line of the library."""
    print(f"wheelrail: warning: {printable(message)}", file=file or sys.stderr)


def main(argv=None):
    with warnings.catch_warnings():
        warnings.showwarning = _show_warning
        warnings.simplefilter("default", WrWarning)  # a result to be used with care: always said
        return _main(argv)


def _main(argv):
    try:
        args = build_parser().parse_args(argv)
        check_output(args)
        return args.func(args) or 0
    except UsageError as e:
        print(f"error: {printable(e)}", file=sys.stderr)
        return 2
    except (WrError, ValueError, OSError) as e:
        print(f"wheelrail: error: {printable(e)}", file=sys.stderr)
        return 2
    except (MemoryError, OverflowError) as e:  # e.g. numpy refusing --n 1e14 samples
        print(f"wheelrail: error: {type(e).__name__}: {printable(e)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("wheelrail: interrupted", file=sys.stderr)
        return 130
