"""Stage export: the settled scene as MuJoCo XML (MJCF), loadable on its own (docs/architecture.md §10).

One body per instance, named after its key ("apple#2" → "apple_2"), at its settled pose; a free
joint on each dynamic body, none on pinned and hanging ones; a geom per convex collision piece
(group 3, hidden in MuJoCo's viewer by default) and a non-colliding geom per visual part (group 2);
the same ground, lights and "front" camera as the PNG preview. Mesh vertex data is written inline
(`<mesh vertex=… face=…>`), so the XML loads from a string with no files beside it.
"""

from __future__ import annotations

from xml.sax.saxutils import escape

from ..layout.poses import Layout


def build_mjcf_spec(layout: Layout):
    """The dressed MjSpec of `layout` (also used by the interactive viewer)."""
    from ..physics.scene import build_spec
    from ..physics.stage import dress

    built = build_spec(layout, visual=True)
    dress(built.spec, layout)
    return built


def export_mjcf(layout: Layout, provenance: dict) -> bytes:
    """MJCF bytes; provenance goes into a leading XML comment."""
    built = build_mjcf_spec(layout)
    xml = built.spec.to_xml()
    lines = [f"{k}: {v}" for k, v in provenance.items()]
    lines.append("settled: " + ("yes" if layout.settled else "no (laid out only)"))
    comment = "<!-- " + escape("; ".join(lines)).replace("--", "- -") + " -->\n"
    return (comment + xml).encode("utf-8")
