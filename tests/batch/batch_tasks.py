"""Batch stage test helpers: stand-in tasks a worker process imports by name (not a test module)."""

import os

from avdt_compiler.batch.work import Job, Result, Settings


def echo_or_die(job: Job, settings: Settings) -> Result:
    """Echo the input back as its json output; a file reading DIE kills its worker outright."""
    if job.data.strip() == b"DIE":
        os._exit(3)  # what a segfault in a native library looks like to the pool
    return Result(job.input, "ok", outputs={"json": job.data}, sha256=job.sha256)
