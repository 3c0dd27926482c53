"""Stage layout: giving an object another size than its typical one (a grown box, a folded towel).

Both `capacity` and `folding` decide a new size for an object before anything is placed; this is
where it is applied: the catalog builds the model at those dimensions and every instance of the
object gets it, with a warning that says what was done (docs/architecture.md §11: a recovery is a warning).
"""

from __future__ import annotations

from .context import Item


class Resizer:
    """The items of one layout, by object, and the way to give an object new dimensions."""

    def __init__(self, items: dict[str, Item], catalog, sink, geoms, registry=None) -> None:
        self.items, self.catalog, self.sink, self.geoms = items, catalog, sink, geoms
        self.registry = registry  # what each relation means: which ones rest a thing on a top or inside
        self.by_object: dict[str, list[str]] = {}
        for key, it in items.items():
            self.by_object.setdefault(it.instance.object_id, []).append(key)

    @staticmethod
    def fixed(item: Item, size_word_too: bool = False) -> bool:
        """The text (or the user) fixed this object's size or model: a placeholder, an asset, given
        dimensions or an explicit model; with `size_word_too`, also a size word ("a small box")."""
        a, m = item.instance.attributes, item.model
        return (
            m.placeholder
            or m.how == "asset"
            or a.dimensions is not None
            or a.model is not None
            or (size_word_too and a.size is not None)
        )

    def resize(self, key: str, dims: tuple[float, float, float], why: str, code: str, note: bool = False) -> None:
        """Every instance of `key`'s object at `dims`; the warning (a note with `note`) reads "'noun'
        <why> (old → new)"."""
        inst, old = self.items[key].instance, self.items[key].model
        model = self.catalog.model_for(
            inst.noun, inst.attributes.model_copy(update={"dimensions": dims}), self.sink, inst.source
        )
        for k in self.by_object[inst.object_id]:
            it = self.items[k]
            self.items[k] = Item(k, it.instance, model, self.geoms.get(model), it.edges)
        report = self.sink.note if note else self.sink.warning
        report(f"'{inst.noun}' {why} ({size_text(old.dims)} → {size_text(dims)})", inst.source, code=code)


def size_text(dims) -> str:
    return " × ".join(f"{v:.2f}" for v in dims) + " m"
