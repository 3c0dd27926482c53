"""Batch stage: compile many inputs into a mirrored output folder, locally or on a Ray cluster.

    inputs.discover ──▶ [Input] ──run.plan──▶ skip / compile ──executor.map──▶ [Result]
                    ──run.write_outputs──▶ OUTDIR/… ──manifest.write──▶ OUTDIR/avdtc-batch.json

Each file is compiled by the ordinary pipeline (`pipeline.compile_text`) inside a worker
process (`local`) or a Ray task (`ray_executor`); the driver alone reads inputs and writes
outputs, so both executors produce the same bytes and a remote cluster needs no shared disk.
The command line that drives it is `commands/batch.py`.
"""
