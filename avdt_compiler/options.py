"""Compile options: one frozen value passed explicitly from the CLI through every stage."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Options:
    seed: int | None = None  # --seed; else the scene's seed setting; else 0 (docs/architecture.md §2)
    physics: bool = True  # --no-physics emits the unsettled layout
    image_size: tuple[int, int] = (1280, 720)  # --size WxH for the PNG preview
    assets: tuple[str, ...] = ()  # --assets DIR (repeatable), relative to the working directory
    werror: bool = False
    lang_check: str = "error"  # --lang-check: a text that is not English is an error | warn | off (architecture §11)

    def seed_for(self, scene_seed: int | None) -> int:
        if self.seed is not None:
            return self.seed
        return 0 if scene_seed is None else scene_seed
