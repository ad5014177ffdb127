"""The one ``sarbot`` command line: the top floor, importing the library, imported by nothing.

Each part's module here (:data:`COMMANDS`) exposes ``add_commands(subparsers)``, which
adds its top-level subcommand, and ``add_bench`` / ``add_eval``, which add its
``sarbot bench ...`` and ``sarbot eval ...`` subcommands; each sets ``func`` on its
parser to a callable ``func(args) -> int``.
"""

from __future__ import annotations

import argparse
import os
import re
import sys

from sarbot import __version__
from sarbot.cli import control, faults, replay, robot, run, sim, station, traversability, victims
from sarbot.config import ConfigError, dump_config, load_config

COMMANDS = (sim, traversability, control, victims, run, robot, station, replay, faults)


def _config_cmd(args: argparse.Namespace) -> int:
    cfg = load_config(args.config)
    if args.config_action == "show":
        sys.stdout.write(dump_config(cfg))
    else:
        print(f"config {args.config or '(defaults)'} is valid")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sarbot", description="Search-and-rescue robot stack.")
    parser.add_argument("--version", action="version", version=f"sarbot {__version__}")
    parser.add_argument("--config", metavar="FILE", help="sarbot YAML config (default: built-in defaults)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    cfg = sub.add_parser("config", help="show or check the configuration")
    cfg_sub = cfg.add_subparsers(dest="config_action", required=True)
    for action, text in (("show", "print the effective config as YAML (every key)"), ("check", "validate the config file")):
        p = cfg_sub.add_parser(action, help=text)
        # also after the subcommand: `sarbot config check --config FILE`
        p.add_argument("--config", metavar="FILE", default=argparse.SUPPRESS, help="sarbot YAML config")
        p.set_defaults(func=_config_cmd)

    bench = sub.add_parser("bench", help="benchmarks: speed is measured here, never in tests")
    bench_sub = bench.add_subparsers(dest="bench_command", required=True, metavar="WHAT")
    evaluation = sub.add_parser("eval", help="evaluations: each part's figures on data with ground truth")
    eval_sub = evaluation.add_subparsers(dest="eval_command", required=True, metavar="WHAT")
    for module in COMMANDS:
        module.add_commands(sub)
        module.add_bench(bench_sub)
        module.add_eval(eval_sub)
    return parser


def _one_line(text: object) -> str:
    return re.sub(r"\s*\n\s*", " ", str(text)).strip()


def _os_error(err: OSError) -> str:
    """``<file>: <reason>`` of an OSError (the file, when it names one)."""
    reason = err.strerror or _one_line(err) or type(err).__name__
    names = [str(n) for n in (err.filename, err.filename2) if n is not None]
    return f"{' -> '.join(names)}: {reason}" if names else reason


def _drop_stdout() -> None:
    """Point the process's stdout at /dev/null: what is left in its buffer cannot be written, and Python
    would say so with a traceback when it flushes it on exit."""
    if sys.stdout is not sys.__stdout__:  # captured (a test): leave it
        return
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError):
        pass


def main(argv: list[str] | None = None) -> int:
    """Run one ``sarbot`` command: the config (``--config``) is validated before any command starts;
    a bad config, a bad value (ValueError) and a failed file operation (OSError: permission denied,
    disk full, a file where a folder is expected) end it with one line on stderr and exit code 2.
    argparse's own errors (a flag's type) keep their usage line."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if getattr(args, "config", None) is not None:
            load_config(args.config)  # every command, whether it reads the config or not
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a full disk or a closed pipe shows here, not after main returned
        return code
    except ConfigError as err:
        print(f"sarbot: {_one_line(err)}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader went away (`sarbot ... | head`): nothing more to say
        _drop_stdout()
        return 2
    except OSError as err:
        if err.filename is None:  # stdout's own failure (a full disk): not again when Python exits
            _drop_stdout()
        print(f"sarbot: error: {_os_error(err)}", file=sys.stderr)
        return 2
    except ValueError as err:
        print(f"sarbot: error: {_one_line(err)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("sarbot: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
