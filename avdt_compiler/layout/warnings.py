"""Stage layout: warnings gathered while placing, one per object and relation (not one per apple)."""

from __future__ import annotations

MESSAGES = {
    "no-free-spot": "no free spot for '{dep}' {rel}{sup}; placed at the nearest free spot instead",
    "relation-unmet": "could not place '{dep}' {rel}{sup} together with its other relations and "
    "without a collision; it stands nearby instead",
    "pin-overlap": "pinned '{dep}' overlaps what was placed before it",
    "pin-off-support": "pinned '{dep}' cannot be {rel} '{sup}' at its pin's x, y; the pin wins, its height too",
    "unreachable": "no path 0.6 m wide leads to '{dep}' from the door (or the room's front side)",
}


class Warnings:
    def __init__(self, graph) -> None:
        self.graph = graph
        self._groups: dict[tuple, list[str]] = {}
        self._info: dict[tuple, tuple] = {}
        self._plugin_errors: dict[str, tuple] = {}
        self._counts: dict[str, int] = {}
        for inst in graph.instances.values():
            self._counts[inst.object_id] = self._counts.get(inst.object_id, 0) + 1

    def add(self, code: str, edge, key: str) -> None:
        inst = self.graph.instances[key]
        if edge is None:
            group = (code, inst.object_id, None, (), None)
            info = (inst.source, "", ())
        else:
            sups = tuple(_object_id(self.graph, s) for s in edge.supporters)
            src = edge.source if edge.source is not None else inst.source
            group = (code, inst.object_id, edge.relation, sups, (src.start, src.end) if src else None)
            info = (src, edge.relation, sups)
        self._groups.setdefault(group, []).append(key)
        self._info[group] = info

    def add_plugin(self, spec, exc: Exception, edge) -> None:
        """A relation hook raised: said once per relation, with the first edge's span."""
        if spec.name not in self._plugin_errors:
            self._plugin_errors[spec.name] = (
                f"the layout hooks of relation '{spec.name}' ({spec.module or '?'}) "
                f"failed: {type(exc).__name__}: {exc}",
                edge.source,
            )

    def snapshot(self):
        return ({k: list(v) for k, v in self._groups.items()}, dict(self._info), dict(self._plugin_errors))

    def restore(self, saved) -> None:
        groups, info, plugin = saved
        self._groups, self._info, self._plugin_errors = (
            {k: list(v) for k, v in groups.items()},
            dict(info),
            dict(plugin),
        )

    def flush(self, sink) -> None:
        for msg, span in self._plugin_errors.values():
            sink.warning(msg, span, code="layout-plugin")
        for group, keys in self._groups.items():
            code, obj = group[0], group[1]
            span, rel, sups = self._info[group]
            msg = MESSAGES[code].format(
                dep=obj, rel=rel.replace("_", " "), sup=" '" + "' and '".join(sups) + "'" if sups else ""
            )
            total = self._counts.get(obj, 1)
            if total > 1:
                msg += f" ({len(keys)} of {total} instances)"
            sink.warning(msg, span, code=f"layout-{code}")
        self._groups.clear()


def _object_id(graph, key: str) -> str:
    """The IR id of an instance key; a room part id (wall_back) is its own id."""
    inst = graph.instances.get(key)
    return inst.object_id if inst is not None else key
