"""Open vocabulary: tools/derive_wordnet.py is deterministic and the committed table is its output."""

from __future__ import annotations

import gzip
import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "tools" / "derive_wordnet.py"
SHIPPED = ROOT / "avdt_compiler" / "vocab" / "data" / "wordnet-nouns.json.gz"
WORDNET = Path("/usr/share/wordnet")
NEEDED = ("data.noun", "index.noun", "index.sense", "noun.exc")

needs_wordnet = pytest.mark.skipif(
    not all((WORDNET / name).is_file() for name in NEEDED),
    reason="Debian's WordNet is not installed (apt-get install wordnet-base wordnet-sense-index); the committed table is used as is",
)


def load_script():
    spec = importlib.util.spec_from_file_location("derive_wordnet", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def derived(tmp_path_factory):
    """One run of the script into a file."""
    script = load_script()
    out = tmp_path_factory.mktemp("derived") / "derived.json.gz"
    assert script.main(["--wordnet", str(WORDNET), "-o", str(out)]) == 0
    return out


@needs_wordnet
def test_committed_table_is_the_scripts_output_byte_for_byte(derived):
    # The committed table was written by another process (another hash seed, another day), so
    # equal bytes also show the script is deterministic; a second run in this process would not
    # add to that (same hash seed) and doubled the file's time.
    assert derived.read_bytes() == SHIPPED.read_bytes(), "rerun tools/derive_wordnet.py and commit"


def test_shipped_table_is_compact_and_self_describing():
    assert SHIPPED.stat().st_size < 3_000_000
    table = json.loads(gzip.decompress(SHIPPED.read_bytes()))
    assert set(table) == {"format", "source", "lexnames", "lex", "hyp", "inst", "lemmas", "exc", "hol"}
    assert len(table["lex"]) == len(table["hyp"].split(";"))
    instances = [int(i) for i in table["inst"].split(",")]
    assert instances == sorted(instances) and 5000 < len(instances) < len(table["lex"]) // 10
    assert "WordNet 3.0" in table["source"]
    assert (SHIPPED.parent / "WORDNET-LICENSE").read_text().count("Princeton University") >= 3


def test_script_reports_missing_wordnet_files(tmp_path, capsys):
    assert load_script().main(["--wordnet", str(tmp_path), "-o", str(tmp_path / "t.json.gz")]) == 1
    assert "wordnet-base" in capsys.readouterr().err
    assert not (tmp_path / "t.json.gz").exists()
