"""Stage catalog: the kind table for household textiles and clothes — towels, table and bed linen, curtains, garments.

Same columns as the other tables. Cloth that lies flat is `flat` (things put down where it lies
stand on it: a vase on the tablecloth) and cloth a person would fold to put it on a small top is
`folds` (layout/folding.py halves it until it fits). Cloth cannot drape here, so what a real
tablecloth or sheet hangs or tucks away is left out: each is the size of the top it covers.
Garments keep their top (collar, waistband) at +Y. The kinds answer to the names a user writes;
the hyponyms WordNet knows (blouse, cardigan, parka, kimono …) reach them through WordNet.
"""

from __future__ import annotations

from .spec import k

D, K, W = "decor", "kitchen", "clothing"
RETAIL = "home textile retail sizes (IKEA, John Lewis typical)"
FOLDING = "retail folding boards: an adult garment folds to about 25 × 30 cm (a knit thicker)"
LAID_FLAT = "EN 13402 / ISO 8559 size charts, adult M laid flat (chest 100 cm, waist 84 cm, inside leg 81 cm)"

SPECS = [
    # Bath and kitchen towels (a bath towel 70 × 140 cm, about 500 g/m²; a hand towel 50 × 100 cm).
    k(
        "towel",
        (0.7, 1.4, 0.01),
        "towel",
        RETAIL,
        "bath towel, beach towel, bath sheet",
        cat=D,
        mass=0.55,
        material="cotton",
        color="teal",
        flat=True,
        folds=True,
        mountable=True,
        wall_variant="hanging towel",
    ),
    k(
        "hand towel",
        (0.5, 1.0, 0.008),
        "towel",
        RETAIL,
        "guest towel, tea towel, dish towel",
        cat=D,
        mass=0.25,
        material="cotton",
        color="white",
        flat=True,
        folds=True,
        p={"band_color": "navy"},
        mountable=True,
        wall_variant="hanging towel",
    ),
    # A bath towel folded lengthwise over a towel rail (0.6 m rail, Neufert bathroom fittings);
    # the rail alone is its own kind (kinds_workshop.py).
    k(
        "hanging towel",
        (0.6, 0.08, 0.75),
        "hanging_towel",
        RETAIL,
        "",
        cat=D,
        mass=0.6,
        material="cotton",
        color="teal",
        hangs=True,
        wall_mount=True,
        mount_z=1.2,
    ),
    # Table linen: a 40 × 40 cm dinner napkin folded in quarters and across (a triangle); a cloth
    # the size of the catalog's 1.2 × 0.8 m four-seat table top (its overhang would need draping).
    k(
        "napkin",
        (0.28, 0.14, 0.006),
        "napkin",
        RETAIL,
        "cloth napkin, dinner napkin, paper napkin",
        cat=K,
        mass=0.03,
        material="cotton",
        color="white",
        flat=True,
        folds=True,
    ),
    k(
        "tablecloth",
        (1.2, 0.8, 0.003),
        "tablecloth",
        RETAIL,
        "table cloth, table cover",
        cat=K,
        mass=0.3,
        material="cotton",
        color="white",
        flat=True,
        folds=True,
    ),
    # A double flat sheet (240 × 260 cm) spread over a 160 × 200 mattress, its tuck-in left out;
    # "sheet" alone stays paper (WordNet's commoner reading), "bedsheet" is no WordNet lemma.
    k(
        "bed sheet",
        (1.5, 1.95, 0.004),
        "bed_sheet",
        RETAIL,
        "bedsheet, flat sheet",
        cat=D,
        mass=0.75,
        material="cotton",
        color="white",
        flat=True,
        folds=True,
    ),
    # One curtain panel, 145 × 250 cm, on its rod (static where it hangs, like a window).
    k(
        "curtain",
        (1.45, 0.12, 2.5),
        "curtain",
        RETAIL,
        "curtain panel",
        cat=D,
        mass=1.5,
        material="fabric",
        color="beige",
        hangs=True,
        wall_mount=True,
        mount_z=1.32,
    ),
    # Folded garments (collar at +Y): a shirt on a folding board, a knit sweater, a terry bathrobe.
    k(
        "shirt",
        (0.25, 0.3, 0.04),
        "folded_garment",
        FOLDING,
        "t shirt, tshirt",
        cat=W,
        mass=0.2,
        material="cotton",
        color="blue",
        folds=True,
        p={"neck": "collar"},
    ),
    k(
        "sweater",
        (0.3, 0.33, 0.07),
        "folded_garment",
        FOLDING,
        "jumper, pullover, hoodie",
        cat=W,
        mass=0.5,
        material="wool",
        color="burgundy",
        folds=True,
        p={"ribs": True},
    ),
    k(
        "robe",
        (0.32, 0.36, 0.09),
        "folded_garment",
        FOLDING,
        "",
        cat=W,
        mass=1.1,
        material="cotton",
        color="white",
        folds=True,
        p={"neck": "shawl", "belt": True},
    ),
    # Garments laid flat, front up (an adult M: jacket 80 × 75 cm with its sleeves down its sides,
    # trousers 50 cm across the hems, 105 cm long; a knee-length dress 100 cm long, an A-line skirt 60 cm).
    k(
        "jacket",
        (0.8, 0.75, 0.03),
        "flat_garment",
        LAID_FLAT,
        "coat",
        cat=W,
        mass=0.9,
        material="wool",
        color="charcoal",
        flat=True,
        folds=True,
        p={"cut": "jacket"},
    ),
    k(
        "trousers",
        (0.5, 1.05, 0.015),
        "flat_garment",
        LAID_FLAT,
        "pants, jeans",
        cat=W,
        mass=0.6,
        material="cotton",
        color="jeans",
        flat=True,
        folds=True,
        p={"cut": "trousers"},
    ),
    k(
        "dress",
        (0.8, 1.0, 0.01),
        "flat_garment",
        LAID_FLAT,
        "",
        cat=W,
        mass=0.35,
        material="fabric",
        color="red",
        flat=True,
        folds=True,
        p={"cut": "dress"},
    ),
    k(
        "skirt",
        (0.6, 0.6, 0.01),
        "flat_garment",
        LAID_FLAT,
        "",
        cat=W,
        mass=0.25,
        material="fabric",
        color="navy",
        flat=True,
        folds=True,
        p={"cut": "skirt"},
    ),
    # WordNet files the shawl as a cloak (an outer garment, so the jacket); it is worn like a scarf.
    k(
        "scarf",
        (0.25, 1.8, 0.008),
        "scarf",
        RETAIL,
        "shawl",
        cat=W,
        mass=0.2,
        material="wool",
        color="red",
        flat=True,
        folds=True,
    ),
    # Small things lying flat (an EU 42 crew sock: 25 cm foot, 20 cm leg; a pair of size-8.5 gloves).
    # WordNet's commonest glove is the baseball mitt: "handwear" claims the hand wear branch, so
    # mittens and gauntlets reach the glove too.
    k("sock", (0.25, 0.29, 0.01), "sock", LAID_FLAT, "", cat=W, mass=0.04, material="cotton", color="grey"),
    k(
        "glove",
        (0.25, 0.26, 0.015),
        "gloves",
        LAID_FLAT,
        "handwear",
        cat=W,
        mass=0.15,
        material="leather",
        color="black",
    ),
]
