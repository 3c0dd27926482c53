"""Stage layout: is a candidate pose admissible — above the ground, inside its support region,
clear of the supporter's rising pieces (a backrest, a bowl's wall, a table's legs) and of every
other placed box (through the spatial grid)? Flat things and a container's contents are stood on."""

from __future__ import annotations

from dataclasses import replace

from .geometry import EPS, boxes_meet
from .room_rules import admissible
from .support import INSIDE, surface_of

FLAT_LEVEL = 0.01  # a rug lying at the level a candidate stands on is stood on, not collided with
MAX_STACK = 8
SIDE_OVERLAP = 0.01  # a side relation's two boxes may overlap this much (the checker allows 2 cm)
MAX_BOX_OVERLAP = 0.2  # of the smaller box; well under the checker's 30 % even after settling


class Checker:
    def __init__(self, engine) -> None:
        self.e = engine
        self._pieces: dict[str, list] = {}  # world pieces of bodies, by key
        self._refs: dict[str, set[str]] = {}  # supporters of an item's side relations

    def forget(self, key: str) -> None:
        self._pieces.pop(key, None)

    def world_pieces(self, key: str) -> list:
        got = self._pieces.get(key)
        if got is None:
            b = self.e.bodies[key]
            got = self._pieces[key] = [p.moved(b.rot, b.pos) for p in b.geom.pieces]
        return got

    def admit(self, item, cand, siblings_ok: bool = False):
        """The candidate, possibly raised onto what it stands on, or None when it cannot be used."""
        if cand.lo[2] < -1e-6:
            return None
        sup = cand.support
        if sup is not None and sup.bounded and not sup.carries_pose(item.geom, cand.rot, cand.pos, cand.fit):
            return None
        if cand.stack:
            cand = self.settle(cand, siblings_ok, item.geom)
            if cand is None:
                return None
            sup = cand.support
        if self.e.room is not None and self.e.room_check and not admissible(self.e, item, cand):
            return None  # outside the room, in a door's clear zone or a window's opening
        if sup is not None and sup.host is not None and self._rests_on(item, sup.host):
            # What the text puts on a bench under a tree is under the tree too: tested against its
            # pieces (trunk, crown), not its box, which holds the whole scene below. Only through
            # the text's own support relations: the checker exempts those chains and no others.
            shelter = self.e.bodies[sup.host].shelter
            if shelter:
                cand = replace(cand, pieces_of=tuple(dict.fromkeys(cand.pieces_of + shelter)))
        mine = _Lazy(item.geom, cand)
        if sup is not None and sup.blockers and mine.hit(sup.blockers):
            return None
        for key in cand.pieces_of:
            if mine.hit(self.world_pieces(key)):
                return None
        ignore = set(cand.pieces_of)
        if sup is not None and sup.host is not None:
            ignore.add(sup.host)
            if siblings_ok:
                ignore.update(self.e.children.get(sup.host, ()))
        refs = self._side_refs(item)
        below = self._held_by(item, sup.host) if sup is not None and sup.host is not None else ()
        for key in self.e.grid.overlapping(cand.lo, cand.hi, EPS, ignore):
            if key in refs and self._overlap_all(key, cand, SIDE_OVERLAP):
                return None  # a side relation's two boxes must not interpenetrate (the checker's rule)
            # Contents of one container may share its room where their pieces stay apart (the
            # stems and blooms of a bouquet), and so may what rests on a thing with what holds
            # that thing up (a cat on the cushion on the armchair, between its arms: the checker
            # exempts such chains); anything else must not overlap much even by box.
            deep = key not in below and not self._same_container(key, sup) and self._too_deep(key, cand)
            if deep or mine.hit(self.world_pieces(key)):
                return None
        return cand

    def _same_container(self, key: str, sup) -> bool:
        other = self.e.bodies[key].support
        return (
            sup is not None
            and sup.mode == INSIDE
            and other is not None
            and other.mode == INSIDE
            and other.host == sup.host
        )

    def _held_by(self, item, host: str) -> set[str]:
        """What holds `host` up through the text's own support relations, when `item` rests on
        `host` by one of its own (the chains the checker exempts from the overlap rule)."""
        if not self._rests_on(item, host):
            return set()
        out: set[str] = set()
        stack = [host]
        while stack:
            k = self.e.items.get(stack.pop())
            if k is None:
                continue
            for e in k.edges:
                if _holding(self.e.registry, e.relation):
                    for s in e.supporters:
                        if s not in out and s in self.e.items:
                            out.add(s)
                            stack.append(s)
        return out

    def _rests_on(self, item, host: str) -> bool:
        return any(host in e.supporters and _holding(self.e.registry, e.relation) for e in item.edges)

    def _side_refs(self, item) -> set[str]:
        refs = self._refs.get(item.key)
        if refs is None:
            refs = self._refs[item.key] = {
                s for e in item.edges if not _holding(self.e.registry, e.relation) for s in e.supporters
            }
        return refs

    def _overlap_all(self, key: str, cand, margin: float) -> bool:
        blo, bhi = self.e.grid.boxes[key]
        return all(min(bhi[a], float(cand.hi[a])) - max(blo[a], float(cand.lo[a])) > margin for a in range(3))

    def _too_deep(self, key: str, cand) -> bool:
        """Boxes that overlap a little may still be apart piece by piece (turned neighbours,
        eggs in a carton); a big box overlap is refused outright (the checker's 30 % rule)."""
        blo, bhi = self.e.grid.boxes[key]
        vol = small_b = small_c = 1.0
        for a in range(3):
            lo, hi = float(cand.lo[a]), float(cand.hi[a])
            vol *= max(0.0, min(bhi[a], hi) - max(blo[a], lo))
            small_b *= bhi[a] - blo[a]
            small_c *= hi - lo
        return vol > MAX_BOX_OVERLAP * min(small_b, small_c)

    def settle(self, cand, siblings_ok: bool = False, geom=None):
        """Stand on a flat thing at this level (a rug), or, in a container, on its other contents
        (unless it may share their space: flowers in a vase)."""
        sup = cand.support
        if sup is None:
            return cand
        bodies = self.e.bodies
        if sup.mode == INSIDE:
            if siblings_ok:
                return cand
            for _ in range(MAX_STACK):
                mine = _Lazy(geom, cand)
                tops = [
                    float(bodies[k].hi[2])
                    for k in self.e.grid.overlapping(cand.lo, cand.hi, EPS)
                    if k != sup.host
                    and bodies[k].support is not None
                    and bodies[k].support.host == sup.host
                    and mine.hit(self.world_pieces(k))
                ]
                if not tops:
                    return cand if sup.rim is None or cand.lo[2] <= sup.rim else None
                cand = cand.raised(max(tops) - cand.lo[2])
            return None
        flats = [
            k
            for k in self.e.grid.overlapping(cand.lo - [0, 0, FLAT_LEVEL], cand.hi, EPS)
            if k != sup.host and bodies[k].kind.flat and abs(bodies[k].lo[2] - cand.lo[2]) <= FLAT_LEVEL
        ]
        if not flats:
            return cand
        top = max(flats, key=lambda k: bodies[k].hi[2])
        flat = surface_of(bodies[top])
        flat.lo2 = None  # standing partly on a rug is fine: no region to stay inside
        # its holding surface, not its box top: a lawn's blades rise above the turf one stands on
        return cand.raised(flat.z - cand.lo[2], flat)


def _holding(registry, relation: str) -> bool:
    spec = registry.get(relation)
    return spec is not None and spec.support


class _Lazy:
    """The candidate's own solid pieces in world space, moved only when a test needs them."""

    def __init__(self, geom, cand) -> None:
        self.geom, self.cand, self._pieces = geom, cand, None

    def hit(self, others) -> bool:
        box = (tuple(self.cand.lo.tolist()), tuple(self.cand.hi.tolist()))
        near = [b for b in others if boxes_meet(box, b.box)]
        if not near:
            return False
        if self._pieces is None:
            self._pieces = [p.moved(self.cand.rot, self.cand.pos) for p in self.geom.pieces]
        # The placed piece first: its planes are ready, the candidate's turn only if needed.
        return any(b.hits_piece(a) for a in self._pieces for b in near)
