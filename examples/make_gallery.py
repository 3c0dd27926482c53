"""Gallery: compile every paper case (../shared/cases/paper.jsonl, or the copy in examples/cases) and the indoor examples to a PNG preview.

Usage: .venv/bin/python examples/make_gallery.py [CASES.jsonl]
Writes examples/gallery/<id>.png and examples/gallery/README.md (text beside picture).
"""

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
AVDTC = Path(sys.executable).with_name("avdtc")
INDOOR = ("hotel_room",)


def main() -> int:
    cases_path = Path(sys.argv[1]) if len(sys.argv) > 1 else HERE / "paper_cases.jsonl"
    out = HERE / "gallery"
    out.mkdir(exist_ok=True)
    cases = [json.loads(l) for l in cases_path.read_text().splitlines() if l.strip()]
    # the indoor examples beside the paper's cases: rooms with walls, a window, a door (docs/architecture.md §13)
    cases += [
        {"id": name, "source": f"indoor example ({name}.txt)", "text": (HERE / f"{name}.txt").read_text().strip()}
        for name in INDOOR
    ]
    rows = [
        "# Gallery: the paper's scenes",
        "",
        "Each scene is the paper's text compiled by `avdtc TEXT --emit png` (seed 0, settled with MuJoCo).",
        "Regenerate with `.venv/bin/python examples/make_gallery.py`.",
        "",
    ]
    env = dict(os.environ, MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            txt = Path(tmp) / f"{case['id']}.txt"
            txt.write_text(case["text"] + "\n")
            png = out / f"{case['id']}.png"
            proc = subprocess.run(
                [str(AVDTC), str(txt), "--emit", "png", "--size", "960x540", "-o", str(png)],
                capture_output=True,
                text=True,
                env=env,
            )
            if proc.returncode != 0:
                print(f"{case['id']}: failed\n{proc.stderr}", file=sys.stderr)
                return 1
            rows += [
                f"## {case.get('source', case['id'])}",
                "",
                f"> {case['text']}",
                "",
                f"![{case['id']}]({png.name})",
                "",
            ]
            print(f"wrote {png}")
    (out / "README.md").write_text("\n".join(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
