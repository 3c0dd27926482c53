"""Batch stage test helpers: input trees, a runner, and a stand-in task a worker imports by name."""

import contextlib
import os
import time
from pathlib import Path

from avdt_compiler.batch.work import Job, Result, Settings
from avdt_compiler.commands.batch import batch_command


def echo_or_die(job: Job, settings: Settings) -> Result:
    """Echo the input back as its json output; a file reading DIE kills its worker outright, one
    reading SLOWDIE kills it a moment later (while other files finish and more are handed out)."""
    if job.data.strip() == b"SLOWDIE":
        time.sleep(0.3)
    if job.data.strip() in (b"DIE", b"SLOWDIE"):
        os._exit(3)  # what a segfault in a native library looks like to the pool
    return Result(job.input, "ok", outputs={"json": job.data}, sha256=job.sha256)


JUNK = b"\x89PNG\r\n\x1a\n" + bytes(range(128, 256))  # not UTF-8 from its first byte
EMIT = ["--emit", "json,dsl", "--quiet"]


def scene(i: int) -> str:
    """Eleven small, different, valid scenes."""
    extra = ["", "lamp color red  above table\n", "chair left_of table\n", "cat beside table\n"][i % 4]
    return f"scene s{i} seed {i}\n\ntable\nbowl on table\napple x{1 + i % 3} in bowl\n{extra}"


ENGLISH = [
    "A table is standing on the carpet. On the table stands a bowl and in the bowl lie 2 apples.\n",
    "A chair is to the left of the desk. On the desk is a lamp.\n",
]


def make_tree(root: Path) -> list[str]:
    """Twelve inputs in nested folders: nine scenes, two English texts and one junk file."""
    names = (
        [f"in/room_{i:02}.scene" for i in range(4)]
        + [f"in/kitchen/k_{i:02}.scene" for i in range(4, 8)]
        + ["in/kitchen/deep/d_08.scene", "in/kitchen/deep/d_09.txt", "in/text_10.txt"]
    )
    english = iter(ENGLISH)
    for i, name in enumerate(names):
        (root / name).parent.mkdir(parents=True, exist_ok=True)
        (root / name).write_text(next(english) if name.endswith(".txt") else scene(i), encoding="utf-8")
    (root / "in/bad").mkdir()
    (root / "in/bad/junk.scene").write_bytes(JUNK)
    return names + ["in/bad/junk.scene"]


def run(root: Path, *argv: str) -> int:
    with contextlib.chdir(root):
        return batch_command(list(argv))


def tree_bytes(folder: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(folder)): p.read_bytes()
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.name != "avdtc-batch.json"
    }


def forkserver_libraries(job: Job, settings: Settings) -> Result:
    """Report which heavy libraries the worker's parent (the forkserver) has mapped, and whether
    this worker had to load spaCy's pipeline itself (it finds it loaded if it forked with it)."""
    from avdt_compiler.nlp.spacy_model import load_pipeline

    maps = Path(f"/proc/{os.getppid()}/maps").read_text(encoding="utf-8", errors="replace")
    found = [name for name in ("libmujoco", "libusd_", "_multiarray_umath") if name in maps]
    return Result(
        job.input,
        "ok",
        outputs={"json": " ".join(found).encode(), "loaded": str(load_pipeline.cache_info().currsize).encode()},
    )
