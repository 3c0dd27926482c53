"""Stage export: the room in glTF (docs/architecture.md §13) — a "Room" node carrying `avdt:room` and `avdt:interior`
in its extras, one child node per part (walls with their openings left out, floor, ceiling)."""

from __future__ import annotations

from ..layout.room_shell import PART_LOOK, box_mesh, shell


def add_room(scene, layout, to_y_up, shaded) -> None:
    """Room nodes under the scene's world frame; nothing outdoors. `to_y_up` is the 4×4 turn into
    glTF's frame, `shaded(mesh, colour, name)` the exporter's mesh preparation."""
    frame = getattr(layout, "room", None)
    if frame is None:
        return
    extras = {"avdt:room": frame.noun, "avdt:interior": [round(float(v), 4) for v in frame.dims]}
    scene.graph.update(frame_from="world", frame_to="Room", matrix=to_y_up, metadata=extras)
    for part, boxes in shell(frame).items():
        if not boxes:
            continue
        color, _ = PART_LOOK[boxes[0].label]
        name = f"room.{part}"
        scene.add_geometry(
            shaded(box_mesh(boxes), color, name),
            geom_name=name,
            node_name=f"Room/{part}",
            parent_node_name="Room",
            metadata={"avdt:part": part, "avdt:semantic": boxes[0].label},
        )
