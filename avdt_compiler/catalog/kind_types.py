"""Stage catalog: the value types of object kinds and of the model resolved for one object."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # trimesh is heavy; the catalog imports it only when meshes are built
    import trimesh


@dataclass(frozen=True)
class Part:
    """A visual part in the model's local frame: metres, Z up, origin at the bottom centre,
    front facing −Y (docs/architecture.md §2)."""

    name: str
    mesh: trimesh.Trimesh
    color: tuple[float, float, float]  # linear RGB in 0..1


# Categories of kinds that have an upright and keep it in a container, a pond or a shed (a duck
# swims, a boat floats, a chair stands); loose small things (fruit, toys, books) lie any way.
UPRIGHT_CATEGORIES = frozenset(
    {"person", "animal", "plant", "vehicle", "building", "furniture", "street", "garden", "bathroom", "lighting"}
)


@dataclass(frozen=True)
class Kind:
    """One catalog entry: what a noun becomes."""

    name: str
    dims: tuple[float, float, float]  # typical width (x), depth (y), height (z) in metres
    synonyms: tuple[str, ...] = ()
    category: str = "misc"
    container: bool = False  # open top, things go `in` it
    surface: bool = False  # has a top that holds things (`on` it)
    surface_height: float | None = None  # height of the holding surface as a fraction of dims[2] (a chair seat: 0.5)
    inner_floor: float = 0.0  # container inner bottom as a fraction of dims[2]
    hangs: bool = False  # lamps, pictures: static when above something
    flat: bool = False  # carpets and rugs: lie flat, others stand on them
    # A piece of ground or a landform (a hill, a terrace, a meadow): things stand on it upright,
    # "in" it too, and it grows in plan for all the text puts on it (docs/architecture.md §6, §7).
    ground: bool = False
    plateau: float | None = None  # share of the footprint (each axis) its level top covers (a hill's)
    rolls: bool = False  # round objects: rolling friction in physics
    folds: bool = False  # textiles: folded to fit the top they lie on (a towel on a stool, layout/folding.py)
    # Rooms (docs/architecture.md §13): how the kind meets the walls and the ceiling of a room.
    wall_mount: bool = False  # hangs on a wall by default (a picture, a whiteboard), its back to the wall
    mountable: bool = False  # stands by default but may hang on a wall when the text puts it there (a TV)
    ceiling_mount: bool = False  # hangs from the ceiling, its top touching it (a pendant lamp, a ceiling fan)
    backs_to_wall: bool = False  # has a back that stands against a free wall by default (a bed, a sofa, a desk)
    opening: bool = False  # a window or a door: set into a wall, where it cuts its opening
    mount_z: float | None = None  # natural height of its centre on a wall (m); None: the layout's default
    sill: float | None = None  # an opening's bottom above the floor: a window's sill, a door's 0
    swing: str = ""  # a door's hinge side seen from inside the room ("left", "right"): the leaf opens inwards
    wall_variant: str = ""  # the kind it becomes on a wall (a TV without its stand, a clock without its foot)
    ceiling_variant: str = ""  # the kind it becomes hanging from the ceiling (a lamp: a pendant lamp)
    density: float = 500.0  # kg/m³ of the solid material (the mesh volume times this is the mass)
    friction: float = 0.6
    material: str = "plastic"
    color: tuple[float, float, float] = (0.7, 0.7, 0.7)
    size_source: str = ""  # where the typical size comes from

    @property
    def keeps_upright(self) -> bool:
        return self.category in UPRIGHT_CATEGORIES


@dataclass(frozen=True)
class ObjectModel:
    """The model of one IR object after the catalog resolved noun and attributes."""

    kind: Kind
    dims: tuple[float, float, float]  # actual size after size words / explicit dimensions
    parts: tuple[Part, ...]  # visual meshes, local frame
    collision: tuple[trimesh.Trimesh, ...]  # convex pieces, local frame (containers stay hollow)
    color: tuple[float, float, float]
    material: str
    friction: float
    mass: float  # kg
    placeholder: bool = False  # an unknown noun shown as a labelled box
    how: str = "exact"  # exact | synonym | hypernym | asset | placeholder
    # A user's asset (docs/assets.md): the file it came from, the prim a USD reference would
    # target (USD files only), and the 4×4 matrix (row-major, column vectors) taking the file's
    # coordinates to this model's local frame, so an exporter can reference the file instead
    # of inlining `parts` (which hold the same triangles, already transformed).
    asset_file: str | None = None
    asset_prim: str | None = None
    asset_transform: tuple[tuple[float, ...], ...] | None = None
