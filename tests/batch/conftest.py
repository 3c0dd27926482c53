"""Batch stage tests: the twelve-file batch, compiled once per session at --jobs 1 and --jobs 2."""

import pytest

from batch_helpers import EMIT, make_tree, run


@pytest.fixture(scope="session")
def twelve(tmp_path_factory):
    """(root, input names, exit status at --jobs 1, at --jobs 2); outputs in root/out1, root/out2."""
    root = tmp_path_factory.mktemp("twelve")
    names = make_tree(root)
    status1 = run(root, "in", "-o", "out1", "--jobs", "1", *EMIT)
    status2 = run(root, "in", "-o", "out2", "--jobs", "2", *EMIT)
    return root, names, status1, status2
