"""Stage export: the stage as binary glTF (GLB) with trimesh, in glTF's Y-up frame (docs/architecture.md §10).

One node per instance, named with the mangling every output shares (names.py: "télé#1" → "tele_1")
and carrying the instance's ids, the original id among them, in its `extras`; under it one child
node per visual part, whose mesh has a PBR material with the part's colour. Each distinct part is
one glTF mesh that every instance of its model uses (one mesh, many nodes). avdtc's Z-up frame (front −Y) becomes glTF's Y-up
frame (front +Z) through the instance transforms: x → x, z → y, −y → z. The bytes depend only on
the layout and the provenance.
"""

from __future__ import annotations

import numpy as np

from ..layout.poses import Layout
from .glb_room import add_room

# avdtc (Z up, viewer at −Y) → glTF (Y up, viewer at +Z): a −90° turn about X.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]])


def _material(color, name: str):
    from trimesh.visual.material import PBRMaterial

    rgba = [float(np.clip(c, 0.0, 1.0)) for c in color] + [1.0]
    return PBRMaterial(name=name, baseColorFactor=rgba, metallicFactor=0.0, roughnessFactor=0.8)


def _shaded(mesh, color, name: str):
    """A copy with crease normals — flat box faces, smooth spheres; the USD writer's corner normals,
    so both outputs shade alike — and one PBR material. Corners that share a position and a normal
    are merged again (trimesh's smooth_shade did the same at ~30 ms a mesh, most of the export)."""
    import trimesh

    from .usd_geometry import corner_normals

    faces = np.asarray(mesh.faces, dtype=np.int64)
    if len(faces) == 0:
        out = trimesh.Trimesh(vertices=np.asarray(mesh.vertices), faces=faces, process=False)
    else:
        points = np.asarray(mesh.vertices, dtype=np.float64)[faces.ravel()]
        normals = np.asarray(corner_normals(mesh), dtype=np.float64)
        keys = np.hstack([np.round(points, 7), np.round(normals, 4)])
        _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
        order = np.argsort(first)  # keep vertices in first-use order: stable, readable files
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        out = trimesh.Trimesh(
            vertices=points[first[order]],
            faces=rank[inverse.ravel()].reshape(-1, 3),
            vertex_normals=normals[first[order]],
            process=False,
        )
    out.visual = trimesh.visual.TextureVisuals(material=_material(color, name))
    return out


def _instance_extras(placed) -> dict:
    inst = placed.instance
    extras = {
        "avdt:object": inst.object_id,
        "avdt:noun": inst.noun,
        "avdt:instance": inst.instance,
        "avdt:kind": placed.model.kind.name,
        "avdt:static": bool(placed.static),
    }
    if inst.sentence:
        extras["avdt:source"] = inst.sentence
    return extras


def build_scene(layout: Layout):
    """The trimesh Scene of the layout, already in glTF's Y-up frame. Each distinct part (mesh and
    colour, by content: prototypes.py) is one glTF mesh, which every instance's part node uses."""
    import trimesh

    from ..physics.scene import pose_matrix
    from .names import safe_names
    from .prototypes import ModelKeys

    # A warm caller's layout keeps the shaded parts (pure functions of mesh, colour and name).
    kept = {} if layout.cache is None else layout.cache.setdefault("glb.shaded", {})

    scene = trimesh.Scene(base_frame="world")
    keys = ModelKeys()
    shared: dict[tuple[str, tuple], str] = {}  # (mesh content, colour) → geometry name
    for name, placed in zip(safe_names([p.key for p in layout.placed]), layout.placed):
        matrix = Z_UP_TO_Y_UP @ pose_matrix(placed.position, placed.rotation)
        scene.graph.update(frame_from="world", frame_to=name, matrix=matrix, metadata=_instance_extras(placed))
        part_names = safe_names([part.name or "part" for part in placed.model.parts], frozenset())
        for part_name, part in zip(part_names, placed.model.parts):
            node = f"{name}/{part_name}"
            ident = (keys.mesh(part.mesh), tuple(round(float(c), 6) for c in part.color))
            if ident in shared:
                scene.graph.update(frame_from=name, frame_to=node, geometry=shared[ident])
                continue
            shared[ident] = f"{placed.model.kind.name}.{part.name}.{len(shared)}"
            memo = (id(part.mesh), tuple(part.color), shared[ident])
            if memo not in kept or kept[memo][0] is not part.mesh:
                kept[memo] = (part.mesh, _shaded(part.mesh, part.color, shared[ident]))
            scene.add_geometry(kept[memo][1], geom_name=shared[ident], node_name=node, parent_node_name=name)
    add_room(scene, layout, Z_UP_TO_Y_UP, _shaded)
    return scene


def _set_view_targets(tree: dict) -> None:
    """bufferView.target for vertex and index data (the Khronos validator's only remark on
    trimesh's output): ARRAY_BUFFER for attributes, ELEMENT_ARRAY_BUFFER for indices."""
    views, accessors = tree.get("bufferViews", []), tree.get("accessors", [])
    for mesh in tree.get("meshes", []):
        for prim in mesh.get("primitives", []):
            for acc in prim.get("attributes", {}).values():
                views[accessors[acc]["bufferView"]]["target"] = 34962
            if "indices" in prim:
                views[accessors[prim["indices"]]["bufferView"]]["target"] = 34963


def export_glb(layout: Layout, provenance: dict) -> bytes:
    """GLB bytes; provenance goes into `asset.extras` and the scene's `extras`."""
    from trimesh.exchange.gltf import export_glb as trimesh_glb

    scene = build_scene(layout)
    scene.metadata["avdtc"] = {str(k): v for k, v in provenance.items()} | {"settled": bool(layout.settled)}

    def stamp(tree: dict) -> None:
        tree["asset"]["generator"] = str(provenance.get("generator", "avdtc"))
        tree["asset"]["extras"] = {"avdt:upAxis": "Y", "avdt:metersPerUnit": 1.0}
        _set_view_targets(tree)

    return trimesh_glb(scene, include_normals=True, tree_postprocessor=stamp)
