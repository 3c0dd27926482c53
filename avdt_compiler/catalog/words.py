"""Stage catalog: the attribute vocabulary — size words, colour names, materials (pure data, no heavy imports)."""

from __future__ import annotations

from dataclasses import dataclass

# Size words scale the kind's typical dimensions (x, y, z). "long" and "wide" stretch the
# horizontal extent, "tall"/"short" only the height: a tall lamp is not a wider lamp.
SIZE_WORDS: dict[str, tuple[float, float, float]] = {
    "tiny": (0.5, 0.5, 0.5),
    "mini": (0.5, 0.5, 0.5),
    "miniature": (0.4, 0.4, 0.4),
    "little": (0.7, 0.7, 0.7),
    "small": (0.7, 0.7, 0.7),
    "smaller": (0.8, 0.8, 0.8),
    "medium": (1.0, 1.0, 1.0),
    "normal": (1.0, 1.0, 1.0),
    "regular": (1.0, 1.0, 1.0),
    "big": (1.4, 1.4, 1.4),
    "large": (1.4, 1.4, 1.4),
    "bigger": (1.2, 1.2, 1.2),
    "larger": (1.2, 1.2, 1.2),
    "huge": (2.0, 2.0, 2.0),
    "giant": (2.0, 2.0, 2.0),
    "enormous": (2.0, 2.0, 2.0),
    "gigantic": (2.5, 2.5, 2.5),
    "massive": (1.6, 1.6, 1.6),
    "tall": (1.0, 1.0, 1.3),
    "high": (1.0, 1.0, 1.3),
    "short": (1.0, 1.0, 0.75),
    "low": (1.0, 1.0, 0.75),
    "long": (1.4, 1.4, 1.0),
    "wide": (1.3, 1.0, 1.0),
    "broad": (1.3, 1.0, 1.0),
    "narrow": (0.75, 1.0, 1.0),
    "smallest": (0.6, 0.6, 0.6),
    "biggest": (1.6, 1.6, 1.6),
    "largest": (1.6, 1.6, 1.6),
    "tallest": (1.0, 1.0, 1.45),
    "oversized": (1.6, 1.6, 1.6),
    "petite": (0.7, 0.7, 0.7),
    "thin": (0.75, 0.75, 1.0),
    "slim": (0.8, 0.8, 1.0),
    "thick": (1.2, 1.2, 1.0),
    "flat": (1.0, 1.0, 0.5),
}


def size_factors(word: str) -> tuple[float, float, float] | None:
    """Scale factors of a size word; "very X" applies X one and a half times; None if unknown."""
    words = word.lower().replace("-", " ").split()
    if not words:
        return None
    very = words[0] in ("very", "extra", "really")
    base = SIZE_WORDS.get(words[-1])
    if base is None or len(words) > (2 if very else 1):
        return None
    return tuple(f**1.5 for f in base) if very else base  # type: ignore[return-value]


def _linear(r: int, g: int, b: int) -> tuple[float, float, float]:
    """sRGB 0..255 → linear RGB 0..1 (USD displayColor and MuJoCo rgba are linear)."""

    def one(c: int) -> float:
        s = c / 255.0
        return round(s / 12.92 if s <= 0.04045 else ((s + 0.055) / 1.055) ** 2.4, 4)

    return (one(r), one(g), one(b))


# Common colour names (CSS/X11 sRGB values) → linear RGB.
COLORS: dict[str, tuple[float, float, float]] = {
    name: _linear(*rgb)
    for name, rgb in {
        "red": (200, 30, 30),
        "green": (40, 150, 50),
        "blue": (30, 70, 200),
        "yellow": (240, 210, 40),
        "orange": (240, 130, 20),
        "purple": (120, 40, 150),
        "violet": (140, 70, 200),
        "pink": (240, 150, 180),
        "brown": (120, 75, 40),
        "black": (20, 20, 20),
        "white": (240, 240, 238),
        "grey": (128, 128, 128),
        "gray": (128, 128, 128),
        "silver": (192, 192, 196),
        "gold": (212, 175, 55),
        "golden": (212, 175, 55),
        "beige": (220, 200, 160),
        "cream": (250, 240, 210),
        "ivory": (255, 250, 235),
        "tan": (210, 180, 140),
        "cyan": (0, 190, 210),
        "turquoise": (64, 224, 208),
        "teal": (0, 128, 128),
        "navy": (20, 30, 110),
        "magenta": (210, 40, 170),
        "maroon": (128, 20, 30),
        "olive": (128, 128, 0),
        "lime": (150, 220, 40),
        "crimson": (220, 20, 60),
        "lavender": (190, 170, 230),
        "indigo": (75, 0, 130),
        "khaki": (195, 176, 145),
        "coral": (255, 127, 80),
        "salmon": (250, 128, 114),
        "charcoal": (54, 69, 79),
        "bronze": (205, 127, 50),
        "copper": (184, 115, 51),
        "mint": (150, 220, 180),
        "burgundy": (128, 0, 32),
        "aqua": (0, 220, 220),
    }.items()
}

# Internal part colours that recipes use besides the object's own ("main") colour.
PALETTE: dict[str, tuple[float, float, float]] = {
    **COLORS,
    **{
        name: _linear(*rgb)
        for name, rgb in {
            "wood": (150, 105, 65),
            "dark wood": (90, 60, 35),
            "light wood": (200, 165, 115),
            "bark": (95, 70, 45),
            "leaf": (60, 130, 50),
            "dark leaf": (35, 90, 40),
            "metal": (170, 172, 178),
            "dark metal": (70, 72, 78),
            "screen": (15, 18, 25),
            "glass": (180, 210, 225),
            "skin": (225, 180, 150),
            "hair": (70, 45, 25),
            "rubber": (30, 30, 30),
            "fabric": (150, 140, 130),
            "stone": (135, 130, 125),
            "soil": (80, 60, 40),
            "sand": (215, 190, 140),
            "grass": (90, 150, 60),
            "paving": (165, 160, 150),
            "fire": (250, 120, 20),
            "paper": (245, 245, 240),
            "brick": (165, 75, 55),
            "roof": (120, 50, 40),
            "jeans": (50, 70, 120),
            "shirt": (190, 60, 50),
            "light": (255, 240, 200),
            "water": (90, 150, 200),
        }.items()
    },
}


def color_rgb(word: str) -> tuple[float, float, float] | None:
    """A colour word ("blue", "dark green", "light-grey") as linear RGB, or None if unknown."""
    words = word.lower().replace("-", " ").split()
    if not words or words[-1] not in COLORS:
        return None
    r, g, b = COLORS[words[-1]]
    for mod in words[:-1]:
        if mod in ("dark", "deep"):
            r, g, b = r * 0.35, g * 0.35, b * 0.35
        elif mod in ("light", "pale", "bright", "pastel"):
            r, g, b = (r + 1) / 2, (g + 1) / 2, (b + 1) / 2
        else:
            return None
    return (round(r, 4), round(g, 4), round(b, 4))


@dataclass(frozen=True)
class Material:
    """A surface material: physics (density of the solid, friction) and look (USD preview surface)."""

    name: str
    density: float  # kg/m³
    friction: float  # sliding friction coefficient against wood-like surfaces
    roughness: float
    metallic: float
    color: tuple[float, float, float]  # display colour when the material word is the only hint
    opacity: float = 1.0


# Densities from engineering tables (The Engineering ToolBox, "Densities of Solids"); friction
# coefficients are typical dry sliding values; roughness/metallic are UsdPreviewSurface settings.
MATERIALS: dict[str, Material] = {
    m.name: m
    for m in (
        Material("wood", 600, 0.5, 0.7, 0.0, PALETTE["wood"]),
        Material("metal", 7800, 0.4, 0.35, 1.0, PALETTE["metal"]),
        Material("steel", 7850, 0.4, 0.3, 1.0, PALETTE["metal"]),
        Material("iron", 7870, 0.45, 0.5, 1.0, PALETTE["dark metal"]),
        Material("aluminium", 2700, 0.4, 0.3, 1.0, COLORS["silver"]),
        Material("brass", 8500, 0.4, 0.3, 1.0, COLORS["gold"]),
        Material("copper", 8940, 0.4, 0.3, 1.0, COLORS["copper"]),
        Material("bronze", 8800, 0.4, 0.35, 1.0, COLORS["bronze"]),
        Material("gold", 19300, 0.4, 0.2, 1.0, COLORS["gold"]),
        Material("silver", 10490, 0.4, 0.2, 1.0, COLORS["silver"]),
        Material("glass", 2500, 0.35, 0.05, 0.0, PALETTE["glass"], 0.4),
        Material("plastic", 950, 0.45, 0.5, 0.0, (0.6, 0.6, 0.6)),
        Material("stone", 2600, 0.6, 0.85, 0.0, PALETTE["stone"]),
        Material("marble", 2700, 0.4, 0.25, 0.0, COLORS["white"]),
        Material("concrete", 2400, 0.7, 0.95, 0.0, (0.45, 0.45, 0.43)),
        Material("brick", 1900, 0.65, 0.9, 0.0, PALETTE["brick"]),
        Material("ceramic", 2400, 0.45, 0.3, 0.0, COLORS["white"]),
        Material("porcelain", 2400, 0.45, 0.2, 0.0, COLORS["ivory"]),
        Material("clay", 1800, 0.55, 0.8, 0.0, COLORS["coral"]),
        Material("fabric", 300, 0.7, 0.95, 0.0, PALETTE["fabric"]),
        Material("cotton", 300, 0.7, 0.95, 0.0, COLORS["white"]),
        Material("wool", 250, 0.75, 1.0, 0.0, COLORS["cream"]),
        Material("velvet", 300, 0.75, 1.0, 0.0, COLORS["burgundy"]),
        Material("leather", 860, 0.6, 0.6, 0.0, COLORS["brown"]),
        Material("rubber", 1100, 0.9, 0.8, 0.0, PALETTE["rubber"]),
        Material("paper", 800, 0.5, 0.9, 0.0, PALETTE["paper"]),
        Material("cardboard", 690, 0.5, 0.9, 0.0, (0.55, 0.4, 0.25)),
        Material("wicker", 350, 0.6, 0.9, 0.0, (0.6, 0.45, 0.25)),
        Material("bamboo", 700, 0.5, 0.7, 0.0, (0.7, 0.6, 0.35)),
        Material("cork", 240, 0.7, 0.9, 0.0, (0.6, 0.45, 0.3)),
        Material("foam", 60, 0.8, 1.0, 0.0, COLORS["yellow"]),
        Material("wax", 900, 0.5, 0.6, 0.0, COLORS["ivory"]),
        Material("food", 1000, 0.6, 0.7, 0.0, (0.6, 0.4, 0.2)),
        Material("plant", 700, 0.6, 0.9, 0.0, PALETTE["leaf"]),
        Material("flesh", 1000, 0.6, 0.8, 0.0, PALETTE["skin"]),
    )
}

# Other words for the same material.
MATERIAL_SYNONYMS = {
    "wooden": "wood",
    "timber": "wood",
    "oak": "wood",
    "pine": "wood",
    "walnut": "wood",
    "metallic": "metal",
    "chrome": "steel",
    "stainless steel": "steel",
    "aluminum": "aluminium",
    "glazed": "ceramic",
    "stoneware": "ceramic",
    "granite": "stone",
    "rock": "stone",
    "cloth": "fabric",
    "textile": "fabric",
    "linen": "fabric",
    "silk": "fabric",
    "woollen": "wool",
    "plush": "fabric",
    "crystal": "glass",
    "acrylic": "plastic",
    "vinyl": "plastic",
    "carton": "cardboard",
    "rattan": "wicker",
    "golden": "gold",
}


def material(word: str) -> Material | None:
    """The material a word names ("wooden" → wood), or None if it names none."""
    w = word.lower().strip()
    return MATERIALS.get(MATERIAL_SYNONYMS.get(w, w))
