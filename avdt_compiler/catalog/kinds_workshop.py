"""Stage catalog: the kind table for the workshop and the bathroom — hand and power tools, a toolbox,
a workbench, a pallet, a forklift, a helmet, a broom, a towel rail, a toothbrush and soap.

Same columns as the other tables (recipes in shapes_tools.py). Hand tools lie flat along Y, so
their width is the head across and their height the thickness on the table.
"""

from __future__ import annotations

from .spec import MAKER, NEUFERT, k

T, F, V, W, B, X = "tool", "furniture", "vehicle", "clothing", "bathroom", "toiletry"
PALLET = "EN 13698-1 EUR pallet (1200 × 800 × 144 mm, about 25 kg)"
FORKLIFT = "counterbalance forklift data typical (1.5–2 t class: 1.1 m wide, 2.1 m mast, 1.15 m forks)"
TOOLS = "DIN/ISO hand tool sizes typical (DIN 3110 wrenches, DIN 1041 claw hammers, ISO 2380 screwdrivers)"

SPECS = [
    # Hand tools, lying flat (a 25 cm 13 mm spanner, a 500 g claw hammer 33 cm long, a 20 cm screwdriver).
    k(
        "screwdriver",
        (0.03, 0.2, 0.03),
        "screwdriver",
        TOOLS,
        "screw driver, flathead screwdriver, phillips screwdriver, flat-head screwdriver",
        cat=T,
        mass=0.1,
        material="plastic",
        color="red",
    ),
    k(
        "hammer",
        (0.13, 0.33, 0.036),
        "hammer",
        TOOLS,
        "claw hammer, mallet, sledgehammer, sledge hammer",
        cat=T,
        mass=0.6,
        material="wood",
        color="light wood",
    ),
    k(
        "wrench",
        (0.045, 0.25, 0.01),
        "wrench",
        TOOLS,
        "spanner, open-end wrench, combination wrench, adjustable wrench, adjustable spanner, monkey wrench",
        cat=T,
        mass=0.2,
        material="steel",
        color="silver",
    ),
    k(
        "saw",
        (0.14, 0.62, 0.025),
        "hand_saw",
        TOOLS,
        "hand saw, handsaw, wood saw, panel saw, hacksaw",
        cat=T,
        mass=0.6,
        material="plastic",
        color="red",
    ),
    # A cordless drill standing on its battery (about 1.5 kg with an 18 V pack).
    k(
        "drill",
        (0.075, 0.24, 0.25),
        "power_drill",
        MAKER,
        "power drill, cordless drill, electric drill, drill driver, hand drill",
        cat=T,
        mass=1.5,
        material="plastic",
        color="orange",
    ),
    # A 48 cm tool tote, open, with a bar handle over its cavity.
    k(
        "toolbox",
        (0.48, 0.24, 0.26),
        "toolbox",
        MAKER,
        "tool box, tool chest, tool case, tool kit, toolkit, tool tote",
        cat="container",
        mass=2.5,
        material="steel",
        color="red",
        container=True,
        inner_floor=0.03,
    ),
    k(
        "workbench",
        (1.5, 0.7, 0.9),
        "workbench",
        NEUFERT,
        "work bench, carpenter's bench, tool bench, joiner's bench",
        cat=F,
        mass=45,
        material="wood",
        color="light wood",
        surface=True,
        backs_to_wall=True,
    ),
    k(
        "pallet",
        (1.2, 0.8, 0.144),
        "pallet",
        PALLET,
        "euro pallet, europallet, eur pallet, wooden pallet, shipping pallet",
        cat="workshop",
        mass=25,
        material="wood",
        color="light wood",
        surface=True,
    ),
    k(
        "forklift",
        (1.15, 3.2, 2.15),
        "forklift",
        FORKLIFT,
        "fork lift, forklift truck, fork-lift truck, fork truck, lift truck",
        cat=V,
        mass=3600,
        material="steel",
        color="yellow",
    ),
    # A hard hat (EN 397): a 22 × 27 cm shell with its peak.
    k(
        "helmet",
        (0.22, 0.28, 0.17),
        "helmet",
        MAKER,
        "hard hat, hardhat, safety helmet, construction helmet, bike helmet, bicycle helmet, crash helmet, "
        "motorcycle helmet",
        cat=W,
        mass=0.4,
        material="plastic",
        color="yellow",
    ),
    # Cleaning and the bathroom.
    k(
        "broom",
        (0.3, 0.07, 1.4),
        "broom",
        MAKER,
        "sweeping brush, push broom, yard broom, besom",
        cat="cleaning",
        mass=0.7,
        material="plastic",
        color="red",
    ),
    # A 60 cm towel bar on two arms, its bar 10 cm proud of the wall, screwed on at about 1.1 m.
    k(
        "towel rail",
        (0.6, 0.1, 0.07),
        "towel_rail",
        NEUFERT,
        "towel bar, towel rack, towel holder, towel rod",
        cat=B,
        mass=0.8,
        material="steel",
        color="silver",
        hangs=True,
        wall_mount=True,
        mount_z=1.1,
    ),
    k(
        "toothbrush",
        (0.018, 0.19, 0.022),
        "toothbrush",
        MAKER,
        "tooth brush, electric toothbrush",
        cat=X,
        mass=0.02,
        material="plastic",
        color="turquoise",
    ),
    k(
        "soap",
        (0.09, 0.06, 0.03),
        "soap",
        MAKER,
        "bar of soap, soap bar, bar soap, cake of soap",
        cat=X,
        mass=0.12,
        material="wax",
        color="cream",
    ),
]
