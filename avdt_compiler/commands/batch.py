"""Command line: `avdtc batch DIR_OR_GLOB… -o OUTDIR --emit FMT[,…] [--jobs N] …` (the batch stage's face).

Exit status: 0 when every file compiled (or was up to date), 1 when any file failed or the
summary could not be written, 2 on a usage error (as every avdtc command), 130 on Ctrl-C after
the files done so far are recorded.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .. import __version__
from ..sources import UsageError
from .common import Parser, add_lang_check, parse_size
from .common import parse_formats as _formats

EXECUTORS = ("local", "ray")


def batch_parser() -> argparse.ArgumentParser:
    from ..pipeline import ALL_FORMATS

    p = Parser(
        prog="avdtc batch",
        description="Compile every .txt and .scene file of folders or glob patterns "
        "into OUTDIR, mirroring their paths; files already up to date are skipped.",
        epilog="the summary, also used to skip up-to-date files on a re-run, is OUTDIR/avdtc-batch.json",
    )
    p.add_argument(
        "inputs",
        nargs="+",
        metavar="DIR_OR_GLOB",
        help="a folder (its .txt and .scene files, "
        "recursively), a quoted glob pattern such as 'in/**/*.txt', or a file",
    )
    p.add_argument("-o", "--output", required=True, metavar="OUTDIR", help="the folder that receives the outputs")
    p.add_argument(
        "--emit", default="usda", help=f"output format(s), comma-separated: {'|'.join(ALL_FORMATS)} (default usda)"
    )
    p.add_argument(
        "--jobs",
        "-j",
        type=int,
        metavar="N",
        help="worker processes (default: the CPUs available); "
        "with --executor ray and no --address, the CPUs of the local Ray instance",
    )
    p.add_argument("--seed", type=int, help="random seed for every file (default: each scene's seed setting, else 0)")
    add_lang_check(p)
    p.add_argument("--no-physics", action="store_true", help="emit the laid-out stages without settling them")
    p.add_argument("--size", default="1280x720", help="PNG preview size WxH (default 1280x720)")
    p.add_argument("--assets", action="append", default=[], metavar="DIR", help="a folder of user models (repeatable)")
    p.add_argument(
        "--executor", choices=EXECUTORS, default="local", help="where the files are compiled (default local)"
    )
    p.add_argument(
        "--address",
        metavar="ADDR",
        help="with --executor ray: the cluster's head, e.g. HEAD:6379 (default: start a local Ray instance)",
    )
    p.add_argument(
        "--force", action="store_true", help="recompile every file, and overwrite hand-edited .scene outputs"
    )
    p.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    p.add_argument("--version", action="version", version=f"avdtc {__version__}")
    return p


def parse_formats(text: str) -> tuple[str, ...]:
    return tuple(_formats(text))


def run(argv: list[str]) -> int:
    return batch_command(argv)


def batch_command(argv: list[str]) -> int:
    try:
        return _batch(argv)
    except UsageError as exc:
        print(f"avdtc batch: error: {exc}", file=sys.stderr)
        return 2


def _batch(argv: list[str]) -> int:
    from ..batch.inputs import discover
    from ..batch.work import Settings
    from ..options import Options

    args = batch_parser().parse_args(argv)
    formats = parse_formats(args.emit)
    if args.jobs is not None and args.jobs < 1:
        raise UsageError(f"--jobs {args.jobs}: must be at least 1")
    if args.address and args.executor != "ray":
        raise UsageError("--address needs --executor ray")
    outdir = Path(args.output)
    if outdir.exists() and not outdir.is_dir():
        raise UsageError(f"-o {args.output}: not a folder")
    inputs = discover(args.inputs, outdir)
    if not inputs:
        raise UsageError(f"no .txt or .scene files in {' '.join(args.inputs)}")
    # asset folders become absolute so that workers (and a local Ray instance) find them
    assets = tuple(str(Path(a).resolve()) for a in args.assets)
    options = Options(
        seed=args.seed,
        physics=not args.no_physics,
        image_size=parse_size(args.size),
        assets=assets,
        lang_check=args.lang_check,
    )
    return _run(args, inputs, outdir, Settings(options, formats))


def _run(args, inputs, outdir: Path, settings) -> int:
    from ..batch.progress import Progress, should_show
    from ..batch.run import Batch, run_batch
    from ..batch.work import ExecutorError

    progress = Progress(should_show(args.quiet))
    batch = Batch(inputs, outdir, settings, args.force, progress)
    try:
        with _executor(args, settings, inputs) as executor:
            summary = run_batch(batch, executor, args.executor)
    except KeyboardInterrupt:
        print(f"avdtc batch: interrupted; the files done so far are recorded in {outdir}", file=sys.stderr)
        return 130
    except OSError as exc:  # OUTDIR itself cannot be written (the manifest)
        print(f"avdtc batch: error: cannot write to {outdir}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    except ExecutorError as exc:  # no worker could start, or the Ray cluster cannot be reached
        print(f"avdtc batch: error: {exc}", file=sys.stderr)
        return 1
    print(summary_line(summary), file=sys.stderr)
    return 1 if summary.counts["failed"] else 0


def _executor(args, settings, inputs):
    warm_nlp = any(i.language == "text" for i in inputs)
    if args.executor == "ray":
        from ..batch.ray_executor import RayExecutor, RayUnavailable

        try:
            return RayExecutor(settings, args.address, args.jobs)
        except RayUnavailable as exc:  # not installed: a usage problem the user fixes with pip
            raise UsageError(str(exc)) from None
    from ..batch.local import LocalExecutor, available_cpus

    return LocalExecutor(settings, args.jobs or available_cpus(), warm_nlp)


def summary_line(s) -> str:
    """`N ok, M with warnings, F failed, S skipped in T s (R files/s …)`: each file in one count,
    the rate over the files compiled in this run (skipped ones cost nothing)."""
    c = s.counts
    busy = s.seconds - s.startup_seconds
    rate = (
        f" ({s.compiled / busy:.1f} files/s after {s.startup_seconds:.1f} s start-up)"
        if s.compiled and busy > 0
        else ""
    )
    return (
        f"avdtc batch: {c['ok'] - s.warned} ok, {s.warned} with warnings, {c['failed']} failed, "
        f"{c['skipped']} skipped in {s.seconds:.1f} s{rate}; summary in {s.manifest_path}"
    )
